// Ray intersection of every shape through Embree, and area sampling.
#include "renderer/core/pcg32.h"
#include "renderer/shapes/accel.h"
#include "renderer/shapes/disk.h"
#include "renderer/shapes/mesh.h"
#include "renderer/shapes/obj.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"
#include "../scene/scene_test_util.h"

using namespace wb;
using namespace wb::test;

namespace {

std::unique_ptr<TriangleMesh> mesh(MeshData data, const MeshOptions& options = {}) {
    return std::make_unique<TriangleMesh>(std::move(data), options, "test", SourceLocation{"test.xml", 7});
}

bool hit(const Shape& shape, const Ray3f& ray, Intersection& its) { return Accel({&shape}).intersect(ray, its); }

}  // namespace

TEST(Sphere, IntersectionIsExact) {
    const Sphere sphere({1, 2, 3}, 0.5f, false);
    Intersection its;
    ASSERT_TRUE(hit(sphere, Ray3f({1, 2, 10}, {0, 0, -1}), its));
    EXPECT_NEAR(its.t, 6.5f, 1e-5f);
    EXPECT_TRUE(its.p.isApprox(Vector3f(1, 2, 3.5f)));
    EXPECT_LT((its.geometric.n - Vector3f(0, 0, 1)).norm(), 1e-6f);
    EXPECT_EQ(its.shape, &sphere);

    // An oblique hit: the normal is exactly (p - c) / r, the point on the surface.
    const Vector3f d = Vector3f(-0.2f, -0.1f, -2.5f).normalized();
    ASSERT_TRUE(hit(sphere, Ray3f({1.2f, 2.1f, 6}, d), its));
    EXPECT_NEAR((its.p - sphere.center()).norm(), 0.5f, 1e-6f);
    EXPECT_LT((its.shading.n - (its.p - sphere.center()) / 0.5f).norm(), 1e-5f);

    // From inside, the far side is hit; a ray pointing away misses.
    ASSERT_TRUE(hit(sphere, Ray3f({1, 2, 3}, {1, 0, 0}), its));
    EXPECT_NEAR(its.t, 0.5f, 1e-6f);
    EXPECT_FALSE(hit(sphere, Ray3f({1, 2, 10}, {0, 0, 1}), its));
    // tmax before the sphere: no hit.
    EXPECT_FALSE(hit(sphere, Ray3f({1, 2, 10}, {0, 0, -1}, 1e-4f, 6.0f), its));
    EXPECT_TRUE(Accel({&sphere}).occluded(Ray3f({1, 2, 10}, {0, 0, -1})));
    EXPECT_FALSE(Accel({&sphere}).occluded(Ray3f({1, 2, 10}, {0, 0, -1}, 1e-4f, 6.0f)));
}

TEST(Sphere, FlipNormalsPointsInward) {
    const Sphere sphere({0, 0, 0}, 1.0f, true);
    Intersection its;
    ASSERT_TRUE(hit(sphere, Ray3f({0, 0, 5}, {0, 0, -1}), its));
    EXPECT_LT((its.shading.n - Vector3f(0, 0, -1)).norm(), 1e-6f);
}

TEST(Sphere, AreaSamplingIsUniformOnTheSurface) {
    const Sphere sphere({0, 1, 0}, 2.0f, false);
    EXPECT_NEAR(sphere.area(), 16 * Pi, 1e-4f);
    PCG32 rng;
    Vector3f mean = Vector3f::Zero();
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const PositionSample s = sphere.sample_position({rng.next_float(), rng.next_float()});
        ASSERT_NEAR((s.p - sphere.center()).norm(), 2.0f, 1e-5f);
        ASSERT_LT((s.n - (s.p - sphere.center()) / 2.0f).norm(), 1e-5f);
        ASSERT_FLOAT_EQ(s.pdf, 1.0f / sphere.area());
        mean += s.p - sphere.center();
    }
    // Uniform on the sphere: each coordinate has mean 0 and sd 2/sqrt(3).
    EXPECT_LT((mean / n).cwiseAbs().maxCoeff(), 0.05f);
}

TEST(Disk, IsTheUnitDiskInZ0FacingPlusZ) {
    const Disk disk(Transform(), false);
    EXPECT_NEAR(disk.area(), Pi, 1e-6f);
    Intersection its;
    ASSERT_TRUE(hit(disk, Ray3f({0.6f, -0.7f, 2}, {0, 0, -1}), its));  // r = 0.922
    EXPECT_NEAR(its.t, 2.0f, 1e-6f);
    EXPECT_LT((its.p - Vector3f(0.6f, -0.7f, 0)).norm(), 1e-6f);
    EXPECT_LT((its.geometric.n - Vector3f(0, 0, 1)).norm(), 1e-6f);
    EXPECT_LT((its.shading.n - Vector3f(0, 0, 1)).norm(), 1e-6f);
    EXPECT_EQ(its.shape, &disk);
    // Exactly round: inside the unit square's corner but outside the circle.
    EXPECT_FALSE(hit(disk, Ray3f({0.72f, -0.72f, 2}, {0, 0, -1}), its));  // r = 1.018
    // From below, parallel to the plane, and beyond tmax.
    EXPECT_TRUE(hit(disk, Ray3f({0, 0, -1}, {0, 0, 1}), its));
    EXPECT_FALSE(hit(disk, Ray3f({0, 0, 1}, {1, 0, 0}), its));
    EXPECT_FALSE(hit(disk, Ray3f({0, 0, 2}, {0, 0, -1}, 1e-4f, 1.5f), its));
    EXPECT_TRUE(Accel({&disk}).occluded(Ray3f({0.1f, 0.2f, 2}, {0, 0, -1})));
    EXPECT_FALSE(Accel({&disk}).occluded(Ray3f({1.1f, 0, 2}, {0, 0, -1})));
}

TEST(Disk, NonUniformScaleGivesAnEllipseAndTheNormalFollowsTheInverseTranspose) {
    // Semi-axes 2 (x) and 0.5 (y), tilted 30 degrees about x, moved up.
    const Transform to_world =
        Transform::scale({2, 0.5f, 1}).then(Transform::rotate({1, 0, 0}, 30)).then(Transform::translate({0, 1, 0}));
    const Disk disk(to_world, false);
    EXPECT_NEAR(disk.area(), Pi, 1e-5f);  // pi * 2 * 0.5
    const Vector3f n(0, -std::sin(deg_to_rad(30.0f)), std::cos(deg_to_rad(30.0f)));
    EXPECT_LT((disk.normal() - n).norm(), 1e-6f);
    Intersection its;
    const Point3f on_x = to_world.apply_point({0.95f, 0, 0}), off_y = to_world.apply_point({0, 1.05f, 0});
    ASSERT_TRUE(hit(disk, Ray3f(on_x + 3.0f * n, -n), its));
    EXPECT_NEAR(its.t, 3.0f, 1e-5f);
    EXPECT_LT((its.p - on_x).norm(), 1e-5f);
    EXPECT_FALSE(hit(disk, Ray3f(off_y + 3.0f * n, -n), its));
    // The bounding box is tight: x reaches +-2, and the samples stay inside it.
    EXPECT_NEAR(disk.bbox().max.x(), 2.0f, 1e-6f);
    // A mirror does not turn the normal (Mitsuba's disk); flip_normals does.
    EXPECT_LT((Disk(Transform::scale({-1, 1, 1}), false).normal() - Vector3f(0, 0, 1)).norm(), 1e-6f);
    EXPECT_LT((Disk(Transform(), true).normal() - Vector3f(0, 0, -1)).norm(), 1e-6f);
    ASSERT_TRUE(hit(Disk(Transform(), true), Ray3f({0, 0, 2}, {0, 0, -1}), its));
    EXPECT_LT((its.shading.n - Vector3f(0, 0, -1)).norm(), 1e-6f);
    EXPECT_THROW(Disk(Transform::scale({1, 0, 1}), false), std::invalid_argument);
}

TEST(Disk, AreaSamplingIsUniformOnTheEllipse) {
    const Transform to_world = Transform::scale({2, 0.5f, 1}).then(Transform::rotate({0, 1, 0}, 40));
    const Disk disk(to_world, false);
    PCG32 rng;
    const int n = 40000;
    int inner = 0;
    for (int i = 0; i < n; ++i) {
        const PositionSample s = disk.sample_position({rng.next_float(), rng.next_float()});
        const Point3f local = to_world.inverse().apply_point(s.p);
        ASSERT_NEAR(local.z(), 0.0f, 1e-5f);
        ASSERT_LE(local.head<2>().squaredNorm(), 1.0f + 1e-5f);
        ASSERT_TRUE(((s.p - disk.bbox().min).array() >= -1e-5f).all() && ((disk.bbox().max - s.p).array() >= -1e-5f).all());
        ASSERT_FLOAT_EQ(s.pdf, 1.0f / disk.area());
        ASSERT_LT((s.n - disk.normal()).norm(), 1e-6f);
        inner += local.head<2>().squaredNorm() < 0.25f;
    }
    // Uniform by area: the ellipse of half the semi-axes holds a quarter
    // (binomial sd 0.0022).
    EXPECT_NEAR(static_cast<double>(inner) / n, 0.25, 0.01);
}

TEST(Rectangle, IsTheUnitSquareInZ0FacingPlusZ) {
    const auto rect = mesh(make_rectangle());
    EXPECT_FLOAT_EQ(rect->area(), 4.0f);
    Intersection its;
    ASSERT_TRUE(hit(*rect, Ray3f({0.5f, -0.25f, 2}, {0, 0, -1}), its));
    EXPECT_NEAR(its.t, 2.0f, 1e-6f);
    EXPECT_LT((its.p - Vector3f(0.5f, -0.25f, 0)).norm(), 1e-6f);
    EXPECT_LT((its.geometric.n - Vector3f(0, 0, 1)).norm(), 1e-6f);
    EXPECT_LT((its.shading.n - Vector3f(0, 0, 1)).norm(), 1e-6f);
    EXPECT_FALSE(hit(*rect, Ray3f({1.01f, 0, 2}, {0, 0, -1}), its));
}

TEST(Rectangle, ToWorldAndFlipNormals) {
    MeshOptions options;
    options.to_world = Transform::scale({2, 3, 1}).then(Transform::rotate({1, 0, 0}, -90)).then(Transform::translate({0, 1, 0}));
    options.flip_normals = true;
    const auto rect = mesh(make_rectangle(), options);
    EXPECT_NEAR(rect->area(), 24.0f, 1e-4f);
    Intersection its;
    // Rotating -90 degrees about x takes +z to +y: the plane y = 1, normal flipped to -y.
    ASSERT_TRUE(hit(*rect, Ray3f({1.5f, 5, 2.5f}, {0, -1, 0}), its));
    EXPECT_NEAR(its.t, 4.0f, 1e-5f);
    EXPECT_LT((its.geometric.n - Vector3f(0, -1, 0)).norm(), 1e-6f);
    EXPECT_LT((its.shading.n - Vector3f(0, -1, 0)).norm(), 1e-6f);
}

TEST(Cube, HasOutwardNormalsOnEveryFace) {
    const auto cube = mesh(make_cube());
    EXPECT_FLOAT_EQ(cube->area(), 24.0f);
    EXPECT_EQ(cube->triangle_count(), 12u);
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            Vector3f outward = Vector3f::Zero();
            outward[axis] = sign;
            Intersection its;
            const Point3f origin = 4.0f * outward + Vector3f(0.1f, 0.2f, 0.3f).cwiseProduct(Vector3f::Ones() - outward.cwiseAbs());
            ASSERT_TRUE(hit(*cube, Ray3f(origin, -outward), its));
            EXPECT_NEAR(its.t, 3.0f, 1e-5f);
            EXPECT_LT((its.geometric.n - outward).norm(), 1e-6f) << "axis " << axis << " sign " << sign;
            EXPECT_LT((its.shading.n - outward).norm(), 1e-6f);
        }
}

// Rays cast in packets (Accel::intersect_n, the checks' shadow rays) find
// what they find one at a time: the same hits and misses, distances,
// points and normals, for a cube, a sphere and an open pyramid, including a
// short last packet. (Not for every ray: along an edge shared by two
// triangles, where the chi2's edge rule bisects, the packet kernel may take
// the other triangle or miss: docs/performance.md, fifth pass.)
TEST(Accel, BatchedRaysFindWhatSingleRaysFind) {
    const auto cube = mesh(make_cube());
    const Sphere sphere(Point3f(3, 0, 0), 0.7f, false);
    MeshData pyramid;
    pyramid.positions = {{-0.5f, -0.5f, 1.5f}, {0.5f, -0.5f, 1.5f}, {0.5f, 0.5f, 1.5f}, {-0.5f, 0.5f, 1.5f}, {0.25f, 0.15f, 1.7f}};
    pyramid.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    const auto tent = mesh(pyramid);
    const Accel accel({cube.get(), &sphere, tent.get()});
    PCG32 rng(4, 1);
    const Point3f origin(0.3f, 2.5f, -3.0f);
    std::vector<Ray3f> rays;
    for (int i = 0; i < 20003; ++i) {
        const Vector3f target(5.0f * rng.next_float() - 1.5f, 3.0f * rng.next_float() - 1.5f, 3.5f * rng.next_float() - 1.5f);
        rays.emplace_back(origin, (target - origin).normalized(), 0.0f, 2.0f + 6.0f * rng.next_float());
    }
    std::vector<Intersection> batch(rays.size());
    accel.intersect_n(rays.size(), rays.data(), batch.data());
    int hits = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        Intersection one;
        const bool hit_one = accel.intersect(rays[i], one);
        ASSERT_EQ(batch[i].shape != nullptr, hit_one) << "ray " << i;
        if (!hit_one) continue;
        ++hits;
        EXPECT_EQ(batch[i].shape, one.shape);
        EXPECT_EQ(batch[i].t, one.t) << "ray " << i;
        EXPECT_EQ(batch[i].p, one.p) << "ray " << i;
        EXPECT_EQ(batch[i].shading.n, one.shading.n) << "ray " << i;
    }
    EXPECT_GT(hits, 200);
    EXPECT_LT(hits, 20000);
}

TEST(TriangleMesh, AreaCdfAndUniformSampling) {
    // Two triangles of area 0.5 and 1.5.
    MeshData data;
    data.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 1}, {5, 0, 1}, {2, 1, 1}};
    data.triangles = {{0, 1, 2}, {3, 4, 5}};
    const auto m = mesh(data);
    EXPECT_FLOAT_EQ(m->area(), 2.0f);
    ASSERT_EQ(m->area_cdf().size(), 2u);
    EXPECT_FLOAT_EQ(m->area_cdf()[0], 0.25f);
    EXPECT_FLOAT_EQ(m->area_cdf()[1], 1.0f);
    PCG32 rng;
    int in_second = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const PositionSample s = m->sample_position({rng.next_float(), rng.next_float()});
        ASSERT_FLOAT_EQ(s.pdf, 0.5f);
        if (s.p.z() > 0.5f) {
            ++in_second;
            ASSERT_GE(s.p.x(), 2.0f);
            ASSERT_LE((s.p.x() - 2.0f) / 3.0f + s.p.y(), 1.0f + 1e-5f);
        } else {
            ASSERT_LE(s.p.x() + s.p.y(), 1.0f + 1e-6f);
        }
    }
    // P(second) = 0.75; the standard error over 2e4 draws is 0.003.
    EXPECT_NEAR(in_second / double(n), 0.75, 0.015);
}

TEST(TriangleMesh, RejectsDegenerateInput) {
    MeshData nan_vertex;
    nan_vertex.positions = {{0, 0, 0}, {1, 0, 0}, {0, std::nanf(""), 0}};
    nan_vertex.triangles = {{0, 1, 2}};
    expect_input_error([&] { mesh(nan_vertex); }, "vertex 2 is not finite", 7);
    MeshData flat;
    flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    flat.triangles = {{0, 1, 2}};
    expect_input_error([&] { mesh(flat); }, "has no surface area", 7);
    MeshData out_of_range = flat;
    out_of_range.triangles = {{0, 1, 3}};
    expect_input_error([&] { mesh(out_of_range); }, "refers to vertex 3 of 3", 7);
    expect_input_error([&] { mesh(MeshData{}); }, "has no triangles", 7);
}

TEST(Obj, ReadsPolygonsNormalsAndUvs) {
    // A quad with per-vertex normals tilted outwards, and a triangle, fan-triangulated.
    const std::string path = write_file("quad.obj", R"(# test
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn -0.6 0 0.8
vn 0.6 0 0.8
vn 0.6 0 0.8
vn -0.6 0 0.8
f 1/1/1 2/2/2 3/3/3 4/4/4
)");
    const MeshData data = load_obj(path, {"scene.xml", 3});
    EXPECT_EQ(data.positions.size(), 4u);
    EXPECT_EQ(data.triangles.size(), 2u);
    EXPECT_EQ(data.normals.size(), 4u);
    EXPECT_EQ(data.uvs.size(), 4u);

    const auto smooth = mesh(data);
    Intersection its;
    ASSERT_TRUE(hit(*smooth, Ray3f({0.5f, 0.2f, 3}, {0, 0, -1}), its));
    // Interpolated normal at x = 0.5: (0.3, 0, 0.8) normalised; the face normal is +z.
    EXPECT_LT((its.shading.n - Vector3f(0.3f, 0, 0.8f).normalized()).norm(), 1e-5f);
    EXPECT_LT((its.geometric.n - Vector3f(0, 0, 1)).norm(), 1e-6f);

    MeshOptions flat;
    flat.face_normals = true;
    const auto faceted = mesh(data, flat);
    EXPECT_FALSE(faceted->has_vertex_normals());
    ASSERT_TRUE(hit(*faceted, Ray3f({0.5f, 0.2f, 3}, {0, 0, -1}), its));
    EXPECT_LT((its.shading.n - Vector3f(0, 0, 1)).norm(), 1e-6f);
}

TEST(Mesh, VertexNormalsEqualToTheFaceNormalsAreDropped) {
    MeshData data;
    data.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}};
    data.triangles = {{0, 1, 2}};
    data.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    EXPECT_FALSE(mesh(data)->has_vertex_normals());
    MeshOptions flipped;
    flipped.flip_normals = true;
    EXPECT_FALSE(mesh(data, flipped)->has_vertex_normals());
    // One normal tilted by 0.5 degrees is shading information: kept.
    data.normals[2] = Normal3f(std::sin(0.0087f), 0, std::cos(0.0087f));
    EXPECT_TRUE(mesh(data)->has_vertex_normals());
}

TEST(Obj, PentagonIsFanTriangulatedAndPartialNormalsAreDropped) {
    const std::string path = write_file("penta.obj", "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 2 0\nv -0.5 1 0\nvn 0 0 1\n"
                                                     "f 1//1 2//1 3//1 4 5\n");
    const MeshData data = load_obj(path, {"scene.xml", 3});
    EXPECT_EQ(data.triangles.size(), 3u);
    EXPECT_TRUE(data.normals.empty());
    for (const auto& tri : data.triangles) EXPECT_EQ(tri[0], data.triangles[0][0]);
}

TEST(Obj, RejectsMissingAndEmptyFiles) {
    expect_input_error([] { load_obj((temp_dir() / "missing.obj").string(), {"scene.xml", 12}); },
                       "cannot open the mesh file", 12);
    const std::string empty = write_file("empty.obj", "# nothing\nv 0 0 0\n");
    expect_input_error([&] { load_obj(empty, {"scene.xml", 5}); }, "holds no faces", 5);
    const std::string bad_index = write_file("badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    expect_input_error([&] { load_obj(bad_index, {"scene.xml", 5}); }, "refer", 5);
}

TEST(Obj, RejectsNonFiniteOrJunkNumbers) {
    const std::string nan = write_file("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    expect_input_error([&] { load_obj(nan, {"scene.xml", 4}); }, "line 2: 'nan' in a 'v' line is not a finite number", 4);
    const std::string inf = write_file("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1e999\nf 1 2 3\n");
    expect_input_error([&] { load_obj(inf, {"scene.xml", 4}); }, "line 4: '1e999'", 4);
    const std::string junk = write_file("junk.obj", "v 0 0 0\nv 1 0x 0\nv 0 1 0\nf 1 2 3\n");
    expect_input_error([&] { load_obj(junk, {"scene.xml", 4}); }, "'0x'", 4);
}
