#include "validation/cli/traversal_ceiling.h"

#include "renderer/core/pcg32.h"
#include "renderer/scene/scene.h"
#include "renderer/shapes/accel.h"
#include "renderer/warps/warps.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <chrono>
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

}  // namespace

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
