// The one-bounce integrators against closed forms and against each other:
// simple (a point light on a plane: I cos theta / r^2), ao (an unoccluded
// plane, and a plane beside a wall that hides half of the cosine-weighted
// hemisphere), whitted and direct against path tracing on scenes where only
// direct light exists, and Mitsuba's direct against path with max_depth 2.
// Estimates are means of many radiance samples along one ray, judged like
// Nori's t-tests: |mean - expected| within 5 standard errors (fixed seeds).
#include "renderer/core/sampler.h"
#include "renderer/integrators/integrator.h"
#include "renderer/scene/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace wb {
namespace {

namespace fs = std::filesystem;

// The scene's own integrator is Mitsuba's path (the Mitsuba dialect has no
// simple or ao); tests attach theirs with set_integrator.
std::unique_ptr<Scene> scene_from(const std::string& body) {
    const fs::path path = fs::temp_directory_path() / fmt::format("wb_direct_{}.xml", ::getpid());
    std::ofstream(path) << R"(<scene version="3.0.0"><integrator type="path"/>
    <sensor type="perspective">
        <transform name="to_world"><lookat origin="0, 5, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film>
    </sensor>)" << body << "</scene>\n";
    auto scene = load_scene(path.string());
    fs::remove(path);
    return scene;
}

// A 200 x 200 diffuse floor in the plane y = 0, facing up.
const std::string Floor = R"(
    <shape type="rectangle">
        <transform name="to_world"><scale value="100, 100, 1"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.6, 0.7"/></bsdf>
    </shape>)";

struct Estimate {
    Color3f mean = Color3f::Zero(), stderr_ = Color3f::Zero();
};

Estimate estimate(const Scene& scene, const Integrator& integrator, const Ray3f& ray, int samples, uint64_t seed) {
    Sampler sampler(1, seed);
    sampler.start_pixel_sample({0, 0}, 0);  // one long stream
    Eigen::Array3d sum = Eigen::Array3d::Zero(), sum_sq = Eigen::Array3d::Zero();
    for (int i = 0; i < samples; ++i) {
        const Eigen::Array3d x = integrator.Li(scene, sampler, ray).cast<double>();
        sum += x;
        sum_sq += x * x;
    }
    const Eigen::Array3d mean = sum / samples;
    const Eigen::Array3d variance = ((sum_sq / samples - mean * mean) * samples / (samples - 1.0)).max(0.0);
    return {mean.cast<float>(), (variance / samples).sqrt().cast<float>()};
}

// Two estimates (or an estimate and an exact value with stderr 0) agree
// within 5 standard errors of their difference.
void expect_agrees(const Estimate& a, const Estimate& b) {
    for (int c = 0; c < 3; ++c) {
        const float tolerance = 5.0f * std::hypot(a.stderr_[c], b.stderr_[c]) + 1e-6f;
        EXPECT_NEAR(a.mean[c], b.mean[c], tolerance) << "channel " << c;
    }
}

std::unique_ptr<Integrator> prepared(const std::string& name, const Scene& scene, const Properties& props = {}) {
    SceneNode node;
    node.category = "integrator";
    node.type = name;
    node.props = props;
    auto integrator = create_integrator(node);
    integrator->preprocess(scene);
    return integrator;
}

// A ray straight down onto floor point p from below the lights.
Ray3f DownOnto(const Point3f& p) { return Ray3f(p + Vector3f(0, 1, 0), Vector3f(0, -1, 0)); }

// Nori's simple: L = energy / (4 pi^2) cos theta / d^2 (a white Lambertian
// surface lit by intensity energy / 4 pi); no sampling, so exact.
TEST(SimpleIntegrator, PointLightOnAPlaneIsIntensityCosineOverDistanceSquared) {
    const auto scene = scene_from(Floor + R"(
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2, 0.2, 1"/><rotate x="1" angle="-90"/><translate value="3, 1, 0"/></transform>
    </shape>)");
    Properties props;
    props.set("position", Vector3f(0.5f, 2, -0.3f));
    props.set("energy", Color3f(10, 20, 30));
    const auto simple = prepared("simple", *scene, props);
    Sampler sampler;
    const Point3f x(1.1f, 0.0f, 0.4f);
    const Vector3f to_light = Point3f(0.5f, 2, -0.3f) - x;
    const float cos_theta = to_light.y() / to_light.norm();
    const Color3f expected = Color3f(10, 20, 30) / (4 * Pi * Pi) * cos_theta / to_light.squaredNorm();
    const Color3f value = simple->Li(*scene, sampler, DownOnto(x));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(value[c], expected[c], 1e-5f * expected[c]);
    // The small square at height 1 around (3, 0) shadows the floor point
    // below it on the line to the light.
    const Point3f shadowed = Point3f(0.5f, 2, -0.3f) + 2.0f * (Point3f(3, 1, 0) - Point3f(0.5f, 2, -0.3f));
    EXPECT_EQ(simple->Li(*scene, sampler, Ray3f(shadowed + Vector3f(0, 0.5f, 0), Vector3f(0, -1, 0)))
                  .matrix(),
              Color3f::Zero().matrix());
}

TEST(AmbientOcclusion, UnoccludedPlaneIsOneAndAWallHidesHalf) {
    const std::string wall = R"(
    <shape type="rectangle">
        <transform name="to_world"><scale value="1000, 1000, 1"/><rotate y="1" angle="-90"/><translate value="2, 0, 0"/></transform>
    </shape>)";
    const auto open = scene_from(Floor);
    const Estimate free = estimate(*open, *prepared("ao", *open), DownOnto({0.3f, 0, 0.2f}), 2000, 3);
    EXPECT_EQ(free.mean.matrix(), Color3f::Ones().matrix());
    // An (almost) infinite vertical wall at x = 2 blocks every direction with
    // a positive x component: half of the cosine-weighted hemisphere,
    // whatever the distance (up to the wall's finite size, < 1e-3 here).
    const auto walled = scene_from(Floor + wall);
    const Estimate half = estimate(*walled, *prepared("ao", *walled), DownOnto({1.0f, 0, 0.2f}), 40000, 4);
    expect_agrees(half, {Color3f::Constant(0.5f), Color3f::Constant(1e-3f)});
}

// A floor under a square light (and nothing else) has only direct light, so
// every estimator of it must agree: whitted (one light sample), direct
// (light and BSDF samples with MIS), path_ems and path_mis.
TEST(DirectLighting, WhittedDirectAndPathTracersAgreeOnDirectOnlyScene) {
    const std::string light = R"(
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5, 0.3, 1"/><rotate x="1" angle="90"/><translate value="0.2, 1.5, 0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 0"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="4, 3, 2"/></emitter>
    </shape>)";
    const auto scene = scene_from(Floor + light);
    const Ray3f ray = DownOnto({0.6f, 0, 0.3f});
    const Estimate reference = estimate(*scene, *prepared("path_mis", *scene), ray, 200000, 5);
    EXPECT_GT(reference.mean.minCoeff(), 0.0f);
    for (const char* name : {"whitted", "direct", "path_ems", "path_mats", "path"}) {
        SCOPED_TRACE(name);
        expect_agrees(estimate(*scene, *prepared(name, *scene), ray, 100000, 6), reference);
    }
}

}  // namespace
}  // namespace wb

namespace wb {
namespace {

// Mitsuba's direct is path tracing cut after two segments: on the Cornell
// box (diffuse walls, a mirror and a glass sphere) along rays onto the back
// wall, the floor, the mirror sphere and the glass sphere.
TEST(DirectLighting, MitsubaDirectEqualsPathWithMaxDepthTwo) {
    const auto scene = load_scene(std::string(WARPBENCH_SOURCE_DIR) + "/scenes/cbox/cbox_mitsuba.xml");
    Properties two_segments;
    two_segments.set("max_depth", int64_t(2));
    const auto path = prepared("path", *scene, two_segments);
    const auto direct = prepared("direct", *scene);
    const auto full = prepared("path", *scene);
    int differs_from_full = 0;
    for (const Point2f pixel : {Point2f(64.5f, 40.5f), Point2f(64.5f, 120.5f), Point2f(40.5f, 100.5f), Point2f(88.5f, 100.5f)}) {
        SCOPED_TRACE(fmt::format("pixel ({}, {})", pixel.x(), pixel.y()));
        const Ray3f ray = scene->camera().generate_ray(pixel);
        const Estimate d = estimate(*scene, *direct, ray, 40000, 7);
        expect_agrees(d, estimate(*scene, *path, ray, 40000, 8));
        // Indirect light is missing: the full path tracer is brighter.
        const Estimate f = estimate(*scene, *full, ray, 40000, 9);
        if (f.mean.sum() - d.mean.sum() > 5 * (f.stderr_.sum() + d.stderr_.sum())) ++differs_from_full;
    }
    EXPECT_GE(differs_from_full, 3) << "max_depth 2 should differ from unbounded paths";
}

}  // namespace
}  // namespace wb
