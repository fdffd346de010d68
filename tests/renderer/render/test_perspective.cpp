// Perspective camera rays: centre, field-of-view edges along each fov_axis,
// the image orientation convention and the clip distances.
#include "renderer/render/perspective.h"

#include <gtest/gtest.h>

using namespace wb;

namespace {

PerspectiveCamera make_camera(Vector2i resolution, float fov_x, const Transform& to_world = Transform(),
                              float near_clip = 1e-2f, float far_clip = 1e4f) {
    PerspectiveParameters p;
    p.resolution = resolution;
    p.fov_x_degrees = fov_x;
    p.near_clip = near_clip;
    p.far_clip = far_clip;
    p.to_world = to_world;
    return PerspectiveCamera(p, create_default_filter());
}

float angle_to_z_degrees(const Vector3f& d) { return rad_to_deg(std::acos(d.normalized().z())); }

}  // namespace

TEST(PerspectiveCamera, CentreRayLooksDownPlusZ) {
    const PerspectiveCamera camera = make_camera({64, 48}, 50);
    const Ray3f ray = camera.generate_ray({32, 24});
    EXPECT_TRUE(ray.o.isZero());
    EXPECT_LT((ray.d - Vector3f(0, 0, 1)).norm(), 1e-6f);
    EXPECT_EQ(camera.resolution(), Vector2i(64, 48));
}

TEST(PerspectiveCamera, HorizontalFovSpansTheImageWidth) {
    const PerspectiveCamera camera = make_camera({64, 48}, 50);
    const Ray3f left = camera.generate_ray({0, 24}), right = camera.generate_ray({64, 24});
    EXPECT_NEAR(angle_to_z_degrees(left.d), 25.0f, 1e-4f);
    EXPECT_NEAR(angle_to_z_degrees(right.d), 25.0f, 1e-4f);
    // Image x runs toward camera-space -x: the left edge looks toward +x.
    EXPECT_GT(left.d.x(), 0.0f);
    EXPECT_LT(right.d.x(), 0.0f);
    // Image y runs downward: the top edge looks toward +y; tan(fov_y/2) = tan(25 deg) * 48/64.
    const Ray3f top = camera.generate_ray({32, 0});
    EXPECT_GT(top.d.y(), 0.0f);
    EXPECT_NEAR(top.d.y() / top.d.z(), std::tan(deg_to_rad(25.0f)) * 0.75f, 1e-6f);
    EXPECT_NEAR(std::abs(left.d.y()), 0.0f, 1e-7f);
}

TEST(PerspectiveCamera, FovAxisConversions) {
    const float aspect = 2.0f;  // 200 x 100
    const float fov = 30.0f;
    // y: the vertical edges are at fov / 2.
    {
        const PerspectiveCamera camera = make_camera({200, 100}, horizontal_fov(fov, FovAxis::Y, aspect));
        EXPECT_NEAR(angle_to_z_degrees(camera.generate_ray({100, 0}).d), 15.0f, 1e-4f);
        EXPECT_NEAR(angle_to_z_degrees(camera.generate_ray({100, 100}).d), 15.0f, 1e-4f);
    }
    // diagonal: the corners are at fov / 2.
    {
        const PerspectiveCamera camera = make_camera({200, 100}, horizontal_fov(fov, FovAxis::Diagonal, aspect));
        EXPECT_NEAR(angle_to_z_degrees(camera.generate_ray({0, 0}).d), 15.0f, 1e-4f);
        EXPECT_NEAR(angle_to_z_degrees(camera.generate_ray({200, 100}).d), 15.0f, 1e-4f);
    }
    // smaller / larger pick the short / long side.
    EXPECT_FLOAT_EQ(horizontal_fov(fov, FovAxis::Smaller, aspect), horizontal_fov(fov, FovAxis::Y, aspect));
    EXPECT_FLOAT_EQ(horizontal_fov(fov, FovAxis::Larger, aspect), fov);
    EXPECT_FLOAT_EQ(horizontal_fov(fov, FovAxis::Smaller, 0.5f), fov);
    EXPECT_FLOAT_EQ(horizontal_fov(fov, FovAxis::Larger, 0.5f), horizontal_fov(fov, FovAxis::Y, 0.5f));
    EXPECT_FLOAT_EQ(horizontal_fov(fov, FovAxis::X, aspect), fov);
    // A square image has the same fov along x and y.
    EXPECT_NEAR(horizontal_fov(fov, FovAxis::Y, 1.0f), fov, 1e-4f);
}

TEST(PerspectiveCamera, WorldImageIsNotMirrored) {
    // Looking down -z from +z with +y up, the viewer's right is world +x: it
    // must appear in the right half of the image.
    const PerspectiveCamera camera = make_camera({100, 100}, 40, Transform::look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}));
    EXPECT_TRUE(camera.generate_ray({50, 50}).o.isApprox(Vector3f(0, 0, 5)));
    EXPECT_LT(camera.generate_ray({50, 50}).d.z(), -0.999f);
    EXPECT_LT(camera.generate_ray({25, 50}).d.x(), 0.0f);
    EXPECT_GT(camera.generate_ray({75, 50}).d.x(), 0.0f);
    EXPECT_GT(camera.generate_ray({50, 10}).d.y(), 0.0f);
}

TEST(PerspectiveCamera, ClipDistancesAreMeasuredAlongZ) {
    const Transform to_world = Transform::look_at({1, 2, 3}, {0, 0, 0}, {0, 0, 1});
    const PerspectiveCamera camera = make_camera({64, 64}, 60, to_world, 0.5f, 20.0f);
    for (const Point2f& film : {Point2f(32, 32), Point2f(0, 0), Point2f(50, 10)}) {
        const Ray3f ray = camera.generate_ray(film);
        EXPECT_NEAR(ray.d.norm(), 1.0f, 1e-6f);
        EXPECT_NEAR(to_world.inverse().apply_point(ray(ray.tmin)).z(), 0.5f, 1e-5f);
        EXPECT_NEAR(to_world.inverse().apply_point(ray(ray.tmax)).z(), 20.0f, 1e-3f);
    }
    // A scaled to_world scales distances too.
    const PerspectiveCamera scaled = make_camera({64, 64}, 60, Transform::scale({2, 2, 2}), 0.5f, 20.0f);
    EXPECT_NEAR(scaled.generate_ray({32, 32}).tmin, 1.0f, 1e-6f);
}
