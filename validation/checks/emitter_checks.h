// Checks of light sampling: every emitter and shape the renderer can make
// emissive, sampled from reference points around it. chi2 of the directions
// sample() draws against pdf() in solid angle, the density the integrators
// use for MIS (found, like theirs, through a ray that hits the light), on a
// warped sphere centred on the light (a small or distant light is a sharp
// lobe); and consistency of sample/eval/pdf. See docs/validation.md.
#pragma once

#include "renderer/emitters/emitter.h"
#include "renderer/shapes/accel.h"
#include "validation/checks/bsdf_checks.h"
#include "validation/checks/chi2_case.h"

#include <memory>
#include <string>
#include <vector>

namespace wb::checks {

// A point from which the light is sampled.
struct ReferencePoint {
    std::string name;  // "far", "close", "inside", "back" (and "origin" for the environment)
    Point3f p{0, 0, 0};
};

// One light, alone in its own ray-query structure.
struct EmitterSetup {
    std::string kind;  // "sphere", "rectangle", "mesh", "cube", "point", "constant"
    std::string zoo;   // the emitter zoo entry it carries, empty when correct
    std::unique_ptr<Shape> shape;  // null for point and constant
    std::unique_ptr<Accel> accel;  // over `shape` only
    std::unique_ptr<Emitter> emitter;
    Point3f centre{0, 0, 0};  // of the light (directions toward it centre the domain)
    bool one_sided = false;   // area lights emit toward their normal only
    std::vector<ReferencePoint> references;
    std::string label() const { return zoo.empty() ? kind : "zoo/" + zoo; }
};

// The kinds above, in suite order.
const std::vector<std::string>& emitter_kinds();

// Builds the light of `kind` (a sphere of radius 0.5 at the origin; the
// rectangle, the mesh and the cube span [-0.5, 0.5] in x and y; the mesh
// is an off-centre pyramid whose four triangles differ in area) with its
// reference points. `zoo` names an entry of renderer/emitters/zoo whose
// shape is `kind`. InputError for unknown names.
std::shared_ptr<const EmitterSetup> make_emitter_setup(const std::string& kind, const std::string& zoo = "");

// chi2 of the directions sample() draws from `ref` against pdf(); samples
// whose point is hidden behind another part of the light (a cube's far
// faces) are absorbed, as the integrators' shadow ray would discard them.
// The domain is the warped sphere centred on the direction toward the
// light, its width from a pilot run (lobe_domain.h). Environments: the
// plain sphere.
Chi2Case make_emitter_case(std::shared_ptr<const EmitterSetup> setup, const ReferencePoint& ref, uint64_t seed);

// At every reference point, `samples` light samples: the weight equals
// eval() / pdf (delta lights: intensity / d^2, the same intensity from
// every point), pdf() of the sampled query and of the query a ray toward
// the sampled point finds equals the pdf sample() returned, eval() of the
// back of a one-sided light is 0; and pdf() of directions that miss the
// light is 0. statistic: the worst relative difference.
CheckOutcome check_emitter_consistency(const EmitterSetup& setup, uint64_t samples, uint64_t seed);

}  // namespace wb::checks
