// The ceiling of `warpbench bench render`: how many rays per second Embree
// alone traces in a scene when the rays are incoherent, as a path tracer's
// are after the first bounce. Origins are uniform in the scene's bounding
// box, directions uniform on the sphere; each ray is one rtcIntersect1 call
// (Accel::nearest_distance) and nothing else: no surface interaction, no
// shading, no sampling in the timed loop.
#pragma once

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

}  // namespace wb::cli
