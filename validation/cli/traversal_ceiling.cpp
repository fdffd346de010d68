#include "validation/cli/traversal_ceiling.h"

#include "renderer/core/pcg32.h"
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"
#include "renderer/shapes/accel.h"
#include "renderer/warps/warps.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <utility>
#include <vector>

namespace wb::cli {
namespace {

// Rays are drawn once, before timing, and traced over and over: 2 MiB,
// more than the caches hold, so the loop does not replay cached rays.
constexpr size_t RayCount = size_t{1} << 16;
constexpr size_t RaysPerTask = 1024;

std::vector<Ray3f> random_rays(const BoundingBox3f& box) {
    PCG32 rng(1, 2);
    std::vector<Ray3f> rays;
    rays.reserve(RayCount);
    const Vector3f extents = box.extents();
    for (size_t i = 0; i < RayCount; ++i) {
        const Vector3f u(rng.next_float(), rng.next_float(), rng.next_float());
        const Point3f origin = box.min + extents.cwiseProduct(u);
        const Vector3f direction = warp::square_to_uniform_sphere({rng.next_float(), rng.next_float()});
        rays.emplace_back(origin, direction);
    }
    return rays;
}

// Traces every ray once; returns how many hit.
size_t trace_all(const Accel& accel, const std::vector<Ray3f>& rays) {
    return tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, rays.size(), RaysPerTask), size_t{0},
        [&](const tbb::blocked_range<size_t>& range, size_t hits) {
            for (size_t i = range.begin(); i < range.end(); ++i) hits += accel.nearest_distance(rays[i]) < Infinity;
            return hits;
        },
        std::plus<>());
}

// Traces the logged rays once, as the render did: the seconds it took and
// how many rays hit (nearest) or were blocked (shadow).
std::pair<double, uint64_t> trace_alone(const Accel& accel, const RayLog& log) {
    const auto start = std::chrono::steady_clock::now();
    uint64_t hits = 0;
    for (const Ray3f& ray : log.nearest) hits += accel.nearest_distance(ray) < Infinity;
    for (const Ray3f& ray : log.shadow) hits += accel.occluded(ray);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), hits};
}

// Few enough samples per logged render that its rays stay in tens of MiB.
constexpr uint32_t LoggedSpp = 2;

}  // namespace

OwnRayTraversal measure_own_ray_traversal(Scene& scene, double seconds, uint64_t seed) {
    OwnRayTraversal result;
    RenderOptions options;
    options.spp = LoggedSpp;
    options.threads = 1;
    options.with_variance = false;
    for (uint64_t pass = 0; result.render_seconds < seconds; ++pass) {
        // The same seed traces the same rays: the timed render does not pay
        // for the logging, the logged one is not timed.
        options.seed = seed + pass;
        result.render_seconds += render(scene, options).seconds;
        scene.start_ray_log();
        render(scene, options);
        const RayLog log = scene.take_ray_log();
        const auto [seconds_alone, hits] = trace_alone(scene.accel(), log);
        result.traversal_seconds += seconds_alone;
        result.rays += log.size();
        result.hits += hits;
    }
    return result;
}

TraversalCeiling measure_traversal_ceiling(const Scene& scene, double seconds, int threads) {
    const std::vector<Ray3f> rays = random_rays(scene.bbox());
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    size_t traced = 0, hits = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0;
    arena.execute([&] {
        do {
            hits += trace_all(scene.accel(), rays);
            traced += rays.size();
            elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        } while (elapsed < seconds);
    });
    return {static_cast<double>(traced) / elapsed, static_cast<double>(hits) / static_cast<double>(traced)};
}

}  // namespace wb::cli
