#include "renderer/phase/hg_blend.h"

#include "renderer/phase/henyey_greenstein.h"
#include "renderer/phase/phase_formulas.h"
#include "renderer/phase/phase_kernels.h"
#include "renderer/core/one_lane.h"

#include <fmt/format.h>

#include <typeinfo>

namespace wb {

namespace pf = phase::formula;

HgBlend::HgBlend(const SceneNode& node)
    : weight_(node.props.get_float_in("weight", 0.3f, 0.0f, 1.0f)),
      g1_(HenyeyGreenstein::read_g(node, "g1", 0.8f)),
      g2_(HenyeyGreenstein::read_g(node, "g2", -0.4f)) {}

float HgBlend::eval(const Vector3f& wi, const Vector3f& wo) const { return pdf(wi, wo); }

float HgBlend::pdf(const Vector3f& wi, const Vector3f& wo) const {
    return pf::hg_blend_density(weight_, g1_, g2_, pf::cosine_between(simd::one_lane(wi), simd::one_lane(wo)));
}

PhaseSample HgBlend::sample(const Vector3f& wi, const Point2f& u) const {
    float ux = 0;
    const bool second = pf::hg_blend_choice(weight_, u.x(), ux);
    const pf::Cosine<float> c = pf::hg_cosine(second ? g2_ : g1_, ux);
    return {simd::eigen_vector(pf::scattered_direction(simd::one_lane(wi), c, u.y())), 1.0f,
            pf::hg_blend_density(weight_, g1_, g2_, c)};
}

// A subclass overriding the one-query code is tested through it.
void HgBlend::sample_n(size_t n, const Vector3f* wi, const Point2f* u, PhaseSample* out) const {
    if (typeid(*this) != typeid(HgBlend)) return PhaseFunction::sample_n(n, wi, u, out);
    WB_SIMD_CALL(hg_blend_sample_n, n, wi, u, weight_, g1_, g2_, out);
}

void HgBlend::eval_n(size_t n, const Vector3f* wi, const Vector3f* wo, float* out) const {
    if (typeid(*this) != typeid(HgBlend)) return PhaseFunction::eval_n(n, wi, wo, out);
    WB_SIMD_CALL(hg_blend_density_n, n, wi, wo, weight_, g1_, g2_, out);
}

void HgBlend::pdf_n(size_t n, const Vector3f* wi, const Vector3f* wo, float* out) const {
    if (typeid(*this) != typeid(HgBlend)) return PhaseFunction::pdf_n(n, wi, wo, out);
    WB_SIMD_CALL(hg_blend_density_n, n, wi, wo, weight_, g1_, g2_, out);
}

std::string HgBlend::to_string() const { return fmt::format("hg_blend(weight={}, g1={}, g2={})", weight_, g1_, g2_); }

}  // namespace wb
