#include "renderer/phase/rayleigh.h"

#include "renderer/phase/phase_formulas.h"
#include "renderer/phase/phase_kernels.h"
#include "renderer/core/one_lane.h"

#include <typeinfo>

namespace wb {

namespace pf = phase::formula;

float RayleighPhase::eval(const Vector3f& wi, const Vector3f& wo) const { return pdf(wi, wo); }

float RayleighPhase::pdf(const Vector3f& wi, const Vector3f& wo) const {
    return pf::rayleigh_density(pf::cosine_between(simd::one_lane(wi), simd::one_lane(wo)));
}

PhaseSample RayleighPhase::sample(const Vector3f& wi, const Point2f& u) const {
    const pf::Cosine<float> c = pf::rayleigh_cosine(u.x());
    return {simd::eigen_vector(pf::scattered_direction(simd::one_lane(wi), c, u.y())), 1.0f, pf::rayleigh_density(c)};
}

// A subclass overriding the one-query code (the zoo) is tested through it.
void RayleighPhase::sample_n(size_t n, const Vector3f* wi, const Point2f* u, PhaseSample* out) const {
    if (typeid(*this) != typeid(RayleighPhase)) return PhaseFunction::sample_n(n, wi, u, out);
    WB_SIMD_CALL(rayleigh_sample_n, n, wi, u, out);
}

void RayleighPhase::eval_n(size_t n, const Vector3f* wi, const Vector3f* wo, float* out) const {
    if (typeid(*this) != typeid(RayleighPhase)) return PhaseFunction::eval_n(n, wi, wo, out);
    WB_SIMD_CALL(rayleigh_density_n, n, wi, wo, out);
}

void RayleighPhase::pdf_n(size_t n, const Vector3f* wi, const Vector3f* wo, float* out) const {
    if (typeid(*this) != typeid(RayleighPhase)) return PhaseFunction::pdf_n(n, wi, wo, out);
    WB_SIMD_CALL(rayleigh_density_n, n, wi, wo, out);
}

}  // namespace wb
