// Ambient occlusion: the cosine-weighted fraction of the hemisphere above the
// first hit that is unoccluded,
//   L = 1/pi \int V(x, w) cos theta dw,
// estimated with cosine-weighted directions, for which every sample is 0 or 1.
// `occlusion_distance` (Mitsuba's name) limits how far occluders count
// (default: unbounded, as Nori); `shading_samples` rays per camera ray.
#include "renderer/integrators/integrators.h"
#include "renderer/scene/scene.h"
#include "renderer/warps/warps.h"

namespace wb {
namespace {

class AmbientOcclusionIntegrator final : public Integrator {
public:
    explicit AmbientOcclusionIntegrator(const Properties& props)
        : distance_(props.has("occlusion_distance")
                        ? props.get_float_in("occlusion_distance", 0.0f, 0.0f, std::numeric_limits<float>::max())
                        : Infinity),
          samples_(props.get_int("shading_samples", 1)) {
        if (samples_ < 1 || samples_ > 1024)
            props.fail("shading_samples", fmt::format("shading_samples {} is invalid: expected 1 to 1024", samples_));
    }

    Color3f Li(const Scene& scene, Sampler& sampler, const Ray3f& ray) const override {
        Intersection its;
        if (!scene.intersect(ray, its)) return Color3f::Zero();
        int64_t visible = 0;
        for (int64_t i = 0; i < samples_; ++i) {
            const Vector3f w = its.to_world(warp::square_to_cosine_hemisphere(sampler.next_2d()));
            if (!scene.occluded(Ray3f(its.p, w, RayEpsilon, distance_))) ++visible;
        }
        return Color3f::Constant(static_cast<float>(visible) / static_cast<float>(samples_));
    }

    std::string to_string() const override {
        return fmt::format("AmbientOcclusionIntegrator[occlusion_distance {}, shading_samples {}]", distance_, samples_);
    }

private:
    float distance_;
    int64_t samples_;
};

}  // namespace

std::unique_ptr<Integrator> make_ao_integrator(const Properties& props) {
    return std::make_unique<AmbientOcclusionIntegrator>(props);
}

}  // namespace wb
