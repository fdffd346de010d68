// The ceilings of `warpbench bench render`. The first: how many rays per second Embree
// alone traces in a scene when the rays are incoherent, as a path tracer's
// are after the first bounce. Origins are uniform in the scene's bounding
// box, directions uniform on the sphere; each ray is one rtcIntersect1 call
// (Accel::nearest_distance) and nothing else: no surface interaction, no
// shading, no sampling in the timed loop.
#pragma once

#include <cstdint>

namespace wb {
class Scene;
}

namespace wb::cli {

struct TraversalCeiling {
    double rays_per_second = 0;
    double hit_fraction = 0;  // rays that hit something
};

// Traces for about `seconds` on `threads` threads (0: all).
TraversalCeiling measure_traversal_ceiling(const Scene& scene, double seconds, int threads);

// How much of a render is traversal: the scene's integrator renders a few
// samples per pixel on one thread (timed), renders them again with the
// same seed while the scene logs every ray, and the same rays are traced
// alone (rtcIntersect1 / rtcOccluded1, no surface interaction; timed),
// repeated until the timed renders took about `seconds`.
// The rays are the render's own, so this is the time a renderer tracing
// them one at a time cannot go below, whatever its shading costs.
struct OwnRayTraversal {
    double render_seconds = 0;     // the timed renders (not logging), one thread
    double traversal_seconds = 0;  // their rays alone, one thread
    uint64_t rays = 0;
    uint64_t hits = 0;  // nearest-hit rays that hit, shadow rays that were blocked
    double share() const { return render_seconds > 0 ? traversal_seconds / render_seconds : 0; }
    double rays_per_second() const { return traversal_seconds > 0 ? static_cast<double>(rays) / traversal_seconds : 0; }
};

OwnRayTraversal measure_own_ray_traversal(Scene& scene, double seconds, uint64_t seed);

}  // namespace wb::cli
