// Visualises the shading normal at the first hit as a colour. Follows Nori's
// NormalIntegrator: the colour is the component-wise absolute value |n|, so
// that surfaces facing -x look as red as those facing +x (Mitsuba's aov
// integrator instead shows n / 2 + 1/2). Black where the ray escapes.
#include "renderer/integrators/integrators.h"
#include "renderer/scene/scene.h"

namespace wb {
namespace {

class NormalsIntegrator final : public Integrator {
public:
    Color3f Li(const Scene& scene, Sampler&, const Ray3f& ray) const override {
        Intersection its;
        if (!scene.intersect(ray, its)) return Color3f::Zero();
        return its.shading.n.cwiseAbs().array();
    }
    std::string to_string() const override { return "NormalsIntegrator[]"; }
};

}  // namespace

std::unique_ptr<Integrator> make_normals_integrator(const Properties&) {
    return std::make_unique<NormalsIntegrator>();
}

}  // namespace wb
