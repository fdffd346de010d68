// Nori-style t-tests of Nori's three path tracers on the analytic scenes:
// each pixel's mean must agree with the closed-form value.
#include "scene_testing.h"

#include "renderer/bsdfs/bsdf.h"
#include "renderer/emitters/area.h"
#include "renderer/shapes/mesh.h"

#include <gtest/gtest.h>

namespace wb {
namespace {

using testing::compare;
using testing::render_scene;

const std::vector<std::string> NoriPathTracers{"path_mats", "path_ems", "path_mis"};

struct Furnace {
    std::string file;
    double albedo;
};

class FurnaceTest : public ::testing::TestWithParam<std::tuple<Furnace, std::string>> {};

// A closed box of albedo a emitting 1 everywhere: L = 1 + a L = 1 / (1 - a).
TEST_P(FurnaceTest, EveryPixelIsOneOverOneMinusAlbedo) {
    const auto& [furnace, integrator] = GetParam();
    const auto r = render_scene("furnace/" + furnace.file, integrator, 256);
    EXPECT_EQ(r.invalid_samples, 0u);
    const double expected = 1.0 / (1.0 - furnace.albedo);
    const auto result = compare(r.image, [&](int, int, int) { return std::pair(expected, 0.0); });
    EXPECT_TRUE(result.agree()) << result.describe();
}

INSTANTIATE_TEST_SUITE_P(Albedos, FurnaceTest,
                         ::testing::Combine(::testing::Values(Furnace{"furnace_05.xml", 0.5}, Furnace{"furnace_08.xml", 0.8}),
                                            ::testing::ValuesIn(NoriPathTracers)),
                         [](const auto& info) {
                             return fmt::format("{}_{}", std::get<0>(info.param).file.substr(8, 2), std::get<1>(info.param));
                         });

// Irradiance at x (normal n) from a uniform Lambertian polygon of unit
// radiance, per unit radiance: E = 1/2 sum_i Theta_i (n . Gamma_i), Theta_i
// the angle the edge v_i v_i+1 subtends at x and Gamma_i the unit normal of
// the plane through x and that edge (Lambert 1760; Arvo 1994, eq. 1). The
// polygon must lie wholly above x's horizon, and x must see its front.
double polygon_irradiance(const std::vector<Point3f>& polygon, const Point3f& x, const Vector3f& n) {
    double sum = 0.0;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const Eigen::Vector3d a = (polygon[i] - x).cast<double>().normalized();
        const Eigen::Vector3d b = (polygon[(i + 1) % polygon.size()] - x).cast<double>().normalized();
        const double theta = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
        sum += theta * n.cast<double>().dot(a.cross(b).normalized());
    }
    return 0.5 * std::abs(sum);
}

// The exact pixel values of scenes/luminaire: the floor's radiance
// f * L * E(x) (diffuse f = rho / pi), averaged over each pixel's footprint
// (the scene uses a box filter) by 12x12 stratified quadrature; the
// luminaire's back and the sky are black.
class LuminaireReference {
public:
    explicit LuminaireReference(const Scene& scene) : scene_(scene) {
        for (const auto& shape : scene.shapes())
            if (shape->emitter()) {
                const auto& mesh = dynamic_cast<const TriangleMesh&>(*shape);
                polygon_ = mesh.data().positions;
                light_normal_ = (polygon_[1] - polygon_[0]).cross(polygon_[2] - polygon_[0]).normalized();
                radiance_ = dynamic_cast<const AreaEmitter&>(*shape->emitter()).radiance();
            }
    }

    Color3f pixel(int px, int py) const {
        constexpr int n = 12;
        Color3f sum = Color3f::Zero();
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                sum += radiance_along(scene_.camera().generate_ray(
                    {static_cast<float>(px) + (static_cast<float>(i) + 0.5f) / n, static_cast<float>(py) + (static_cast<float>(j) + 0.5f) / n}));
        return sum / static_cast<float>(n * n);
    }

private:
    Color3f radiance_along(const Ray3f& ray) const {
        Intersection its;
        if (!scene_.intersect(ray, its) || its.shape->emitter()) return Color3f::Zero();
        if ((its.p - polygon_[0]).dot(light_normal_) <= 0.0f) return Color3f::Zero();
        const BSDFQuery up(Vector3f(0, 0, 1), Vector3f(0, 0, 1));
        const Color3f f = its.shape->bsdf()->eval(up);
        return f * radiance_ * static_cast<float>(polygon_irradiance(polygon_, its.p, its.shading.n));
    }

    const Scene& scene_;
    std::vector<Point3f> polygon_;
    Vector3f light_normal_;
    Color3f radiance_;
};

class LuminaireTest : public ::testing::TestWithParam<std::string> {};

TEST_P(LuminaireTest, FloorRadianceMatchesTheClosedForm) {
    const auto scene = load_scene(testing::scene_path("luminaire/luminaire.xml"));
    const LuminaireReference reference(*scene);
    const auto r = render_scene("luminaire/luminaire.xml", GetParam(), 1024);
    EXPECT_EQ(r.invalid_samples, 0u);
    std::vector<Color3f> exact(static_cast<size_t>(r.image.width() * r.image.height()));
    for (int y = 0; y < r.image.height(); ++y)
        for (int x = 0; x < r.image.width(); ++x) exact[static_cast<size_t>(y * r.image.width() + x)] = reference.pixel(x, y);
    const auto result = compare(r.image, [&](int x, int y, int c) {
        return std::pair(static_cast<double>(exact[static_cast<size_t>(y * r.image.width() + x)][c]), 0.0);
    });
    EXPECT_TRUE(result.agree()) << result.describe();
}

INSTANTIATE_TEST_SUITE_P(NoriPathTracers, LuminaireTest, ::testing::ValuesIn(NoriPathTracers));

// Lambert's formula in its two limits: a polygon covering the whole upper
// hemisphere gives E = pi; a tiny one straight overhead acts as a point,
// E = area / h^2.
TEST(PolygonIrradiance, HemisphereAndPointLimits) {
    const auto square = [](float half, float height) {
        return std::vector<Point3f>{{-half, height, -half}, {half, height, -half}, {half, height, half}, {-half, height, half}};
    };
    EXPECT_NEAR(polygon_irradiance(square(1e4f, 1.0f), Point3f(0, 0, 0), Vector3f(0, 1, 0)), Pi, 1e-3);
    EXPECT_NEAR(polygon_irradiance(square(0.01f, 2.0f), Point3f(0, 0, 0), Vector3f(0, 1, 0)), 4e-4 / 4.0, 1e-8);
}

}  // namespace
}  // namespace wb
