// Visualises the ray parameter t of the first hit in all three channels (the
// distance to the camera, since camera rays have unit direction). Zero where
// the ray escapes.
#include "renderer/integrators/integrators.h"
#include "renderer/scene/scene.h"

namespace wb {
namespace {

class DepthIntegrator final : public Integrator {
public:
    Color3f Li(const Scene& scene, Sampler&, const Ray3f& ray) const override {
        Intersection its;
        if (!scene.intersect(ray, its)) return Color3f::Zero();
        return Color3f::Constant(its.t);
    }
    std::string to_string() const override { return "DepthIntegrator[]"; }
};

}  // namespace

std::unique_ptr<Integrator> make_depth_integrator(const Properties&) {
    return std::make_unique<DepthIntegrator>();
}

}  // namespace wb
