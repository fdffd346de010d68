// Nori's Whitted-style integrator (programming assignment 4): at a
// non-specular surface, emitted radiance plus one light sample of the area
// lights; at a mirror or dielectric, emitted radiance plus the radiance along
// the sampled specular direction, continued with probability 0.95 (Russian
// roulette, so that paths between facing mirrors end).
#include "renderer/integrators/direct_lighting.h"
#include "renderer/integrators/integrators.h"
#include "renderer/scene/scene.h"
#include "renderer/shapes/shape.h"

namespace wb {
namespace {

constexpr float ContinueProbability = 0.95f;

class WhittedIntegrator final : public Integrator {
public:
    explicit WhittedIntegrator(const Properties& props) : lights_(props) {}

    void preprocess(const Scene& scene) override { lights_.preprocess(scene); }

    Color3f Li(const Scene& scene, Sampler& sampler, const Ray3f& camera_ray) const override {
        Color3f radiance = Color3f::Zero(), throughput = Color3f::Ones();
        Ray3f ray = camera_ray;
        while (true) {
            Intersection its;
            if (!scene.intersect(ray, its)) {
                radiance += throughput * lights_.in_environment(ray).radiance;
                break;
            }
            radiance += throughput * lights_.on_surface(ray, its).radiance;
            const BSDF& bsdf = *its.shape->bsdf();
            const Vector3f wi = its.to_local(-ray.d);
            if (!bsdf.is_delta()) {
                radiance += throughput * lights_.sample(scene, its, bsdf, wi, sampler).value;
                break;
            }
            if (!(sampler.next_1d() < ContinueProbability)) break;
            BSDFQuery rec(wi);
            const BSDFSample bs = bsdf.sample(rec, sampler.next_1d(), sampler.next_2d());
            if (!(bs.pdf > 0.0f)) break;
            throughput *= bs.weight / ContinueProbability;
            ray = Ray3f(its.p, its.to_world(rec.wo));
        }
        return radiance;
    }

    std::string to_string() const override { return "WhittedIntegrator[]"; }

private:
    DirectLighting lights_;
};

}  // namespace

std::unique_ptr<Integrator> make_whitted_integrator(const Properties& props) {
    return std::make_unique<WhittedIntegrator>(props);
}

}  // namespace wb
