// MIS weights form a partition of unity, checked through the integrators'
// own code: at shading points of a small scene holding a light of every
// kind that can be hit (sphere, rectangle, cube, constant environment; and a
// point light, which MIS leaves out), a direction reached by light sampling
// (DirectLighting::sample: its light pdf and the BSDF's pdf for it) and the
// same direction as BSDF sampling would see it (the BSDF's pdf, the light pdf
// DirectLighting::on_surface / in_environment give its hit), and likewise
// every BSDF-sampled direction that finds a light, get weights from the
// integrator's MisRule (renderer/integrators/mis.h) that must sum to 1.
#pragma once

#include "renderer/integrators/mis.h"
#include "renderer/scene/scene.h"
#include "validation/checks/bsdf_checks.h"

#include <memory>
#include <string>
#include <vector>

namespace wb::checks {

// The floor (z = 0, facing +z) under the lights; built once per call.
std::shared_ptr<const Scene> make_mis_scene();

// Every integrator that combines light and BSDF sampling, with its rule
// (create_integrator(name)->mis_rule()).
struct MisIntegrator {
    std::string name;
    MisRule rule;
};
std::vector<MisIntegrator> mis_integrators();

// `samples` light samples and `samples` BSDF samples at each of a few floor
// points, with `bsdf` shading the floor and `rule` weighting. statistic:
// the largest |w_light + w_bsdf - 1|; samples: the directions tested.
CheckOutcome check_mis_partition(const Scene& scene, const MisRule& rule, const BsdfSetup& bsdf, uint64_t samples,
                                 uint64_t seed);

}  // namespace wb::checks
