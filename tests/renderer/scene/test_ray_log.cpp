// The scene's ray log (for `warpbench bench render`'s own-ray traversal):
// it keeps exactly the rays a render traced, only while logging, and the
// same seed logs the same rays whatever the thread count.
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"
#include "renderer/shapes/accel.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace wb {
namespace {

RenderOptions one_spp(int threads) {
    RenderOptions options;
    options.spp = 1;
    options.seed = 3;
    options.threads = threads;
    return options;
}

// Rays in a canonical order, so logs of different thread counts compare.
std::vector<std::array<float, 8>> sorted(const std::vector<Ray3f>& rays) {
    std::vector<std::array<float, 8>> out;
    for (const Ray3f& r : rays) out.push_back({r.o.x(), r.o.y(), r.o.z(), r.d.x(), r.d.y(), r.d.z(), r.tmin, r.tmax});
    std::sort(out.begin(), out.end());
    return out;
}

TEST(RayLog, KeepsEveryRayTracedWhileLoggingAndNoneAfter) {
    auto scene = load_scene(test::source_path("scenes/cbox/cbox_mitsuba.xml"));
    scene->reset_ray_count();
    scene->start_ray_log();
    render(*scene, one_spp(2));
    const RayLog log = scene->take_ray_log();
    EXPECT_EQ(log.size(), scene->rays_traced());
    // A path tracer with next-event estimation traces both kinds.
    EXPECT_GE(log.nearest.size(), 128u * 128u);  // at least the camera rays
    EXPECT_GT(log.shadow.size(), 0u);

    // Traced again alone, the logged rays find what the render found:
    // every camera ray of the closed box hits a wall.
    size_t hits = 0;
    for (const Ray3f& ray : log.nearest) hits += scene->accel().nearest_distance(ray) < Infinity;
    EXPECT_GE(hits, 128u * 128u);

    render(*scene, one_spp(2));
    EXPECT_EQ(scene->take_ray_log().size(), 0u) << "logging must stop at take_ray_log()";
}

TEST(RayLog, SameSeedLogsTheSameRaysOnOneAndTwoThreads) {
    auto scene = load_scene(test::source_path("scenes/cbox/cbox_mitsuba.xml"));
    scene->start_ray_log();
    render(*scene, one_spp(1));
    const RayLog one = scene->take_ray_log();
    scene->start_ray_log();
    render(*scene, one_spp(2));
    const RayLog two = scene->take_ray_log();
    EXPECT_EQ(sorted(one.nearest), sorted(two.nearest));
    EXPECT_EQ(sorted(one.shadow), sorted(two.shadow));
}

}  // namespace
}  // namespace wb
