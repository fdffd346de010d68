// Nori's `simple` integrator (programming assignment 2): one point light of
// power `energy` at `position`, no BSDF, radiance
//   L = energy / (4 pi^2) * max(0, cos theta) / |x - p|^2 * V(x <-> p),
// i.e. a white Lambertian surface (1 / pi) lit by intensity energy / (4 pi).
// Without properties (--integrator simple) the light sits at the origin with
// energy 4 pi^2, so that L = cos theta / d^2.
#include "renderer/integrators/integrators.h"
#include "renderer/scene/scene.h"

namespace wb {
namespace {

class SimpleIntegrator final : public Integrator {
public:
    explicit SimpleIntegrator(const Properties& props)
        : position_(props.get_vector("position", Point3f(0, 0, 0))),
          energy_(props.get_color("energy", Color3f::Constant(4.0f * Pi * Pi))) {
        if (!position_.allFinite()) props.fail("position", "the light position must be finite");
        if (!energy_.allFinite() || (energy_ < 0.0f).any()) props.fail("energy", "the energy must be finite and non-negative");
    }

    Color3f Li(const Scene& scene, Sampler&, const Ray3f& ray) const override {
        Intersection its;
        if (!scene.intersect(ray, its)) return Color3f::Zero();
        const Vector3f to_light = position_ - its.p;
        const float d2 = to_light.squaredNorm();
        const float d = std::sqrt(d2);
        const float cos_theta = its.shading.n.dot(to_light) / d;
        if (!(cos_theta > 0.0f) || scene.occluded(Ray3f(its.p, to_light / d, RayEpsilon, d))) return Color3f::Zero();
        return energy_ * (cos_theta / (4.0f * Pi * Pi * d2));
    }

    std::string to_string() const override {
        return fmt::format("SimpleIntegrator[position ({}, {}, {}), energy ({}, {}, {})]", position_.x(),
                           position_.y(), position_.z(), energy_.x(), energy_.y(), energy_.z());
    }

private:
    Point3f position_;
    Color3f energy_;
};

}  // namespace

std::unique_ptr<Integrator> make_simple_integrator(const Properties& props) {
    return std::make_unique<SimpleIntegrator>(props);
}

}  // namespace wb
