#include "renderer/phase/isotropic.h"

#include "renderer/phase/phase_formulas.h"
#include "renderer/phase/phase_kernels.h"
#include "renderer/core/one_lane.h"

#include <typeinfo>

namespace wb {

float IsotropicPhase::eval(const Vector3f& wi, const Vector3f& wo) const { return pdf(wi, wo); }

float IsotropicPhase::pdf(const Vector3f&, const Vector3f&) const { return phase::formula::isotropic_density<float>(); }

PhaseSample IsotropicPhase::sample(const Vector3f&, const Point2f& u) const {
    return {simd::eigen_vector(phase::formula::isotropic_direction(simd::one_lane(u))), 1.0f,
            phase::formula::isotropic_density<float>()};
}

void IsotropicPhase::sample_n(size_t n, const Vector3f* wi, const Point2f* u, PhaseSample* out) const {
    // A subclass overriding sample() (the zoo) is tested through its own code.
    if (typeid(*this) != typeid(IsotropicPhase)) return PhaseFunction::sample_n(n, wi, u, out);
    WB_SIMD_CALL(isotropic_sample_n, n, u, out);
}

}  // namespace wb
