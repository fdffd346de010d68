#include "renderer/phase/henyey_greenstein.h"

#include "renderer/phase/phase_formulas.h"
#include "renderer/phase/phase_kernels.h"
#include "renderer/core/one_lane.h"

#include <fmt/format.h>

#include <cmath>
#include <typeinfo>

namespace wb {

namespace pf = phase::formula;

HenyeyGreenstein::HenyeyGreenstein(float g) : g_(g) {
    if (!(std::abs(g) < 1.0f)) throw InputError(fmt::format("hg: g = {} must lie in (-1, 1)", g));
}

HenyeyGreenstein::HenyeyGreenstein(const SceneNode& node) : g_(read_g(node, "g", 0.8f)) {}

float HenyeyGreenstein::read_g(const SceneNode& node, const std::string& name, float def) {
    const float g = node.props.get_float(name, def);
    // Mitsuba refuses |g| >= 1 too: the density is a Dirac delta (g = +-1).
    if (!(std::abs(g) < 1.0f)) node.props.fail(name, fmt::format("{} = {} must lie in (-1, 1)", name, g));
    return g;
}

float HenyeyGreenstein::eval(const Vector3f& wi, const Vector3f& wo) const { return pdf(wi, wo); }

float HenyeyGreenstein::pdf(const Vector3f& wi, const Vector3f& wo) const {
    return pf::hg_density(g_, pf::cosine_between(simd::one_lane(wi), simd::one_lane(wo)));
}

PhaseSample HenyeyGreenstein::sample(const Vector3f& wi, const Point2f& u) const {
    const pf::Cosine<float> c = pf::hg_cosine(g_, u.x());
    return {simd::eigen_vector(pf::scattered_direction(simd::one_lane(wi), c, u.y())), 1.0f, pf::hg_density(g_, c)};
}

// A subclass overriding the one-query code (the zoo) is tested through it.
void HenyeyGreenstein::sample_n(size_t n, const Vector3f* wi, const Point2f* u, PhaseSample* out) const {
    if (typeid(*this) != typeid(HenyeyGreenstein)) return PhaseFunction::sample_n(n, wi, u, out);
    WB_SIMD_CALL(hg_sample_n, n, wi, u, g_, out);
}

void HenyeyGreenstein::eval_n(size_t n, const Vector3f* wi, const Vector3f* wo, float* out) const {
    if (typeid(*this) != typeid(HenyeyGreenstein)) return PhaseFunction::eval_n(n, wi, wo, out);
    WB_SIMD_CALL(hg_density_n, n, wi, wo, g_, out);
}

void HenyeyGreenstein::pdf_n(size_t n, const Vector3f* wi, const Vector3f* wo, float* out) const {
    if (typeid(*this) != typeid(HenyeyGreenstein)) return PhaseFunction::pdf_n(n, wi, wo, out);
    WB_SIMD_CALL(hg_density_n, n, wi, wo, g_, out);
}

std::string HenyeyGreenstein::to_string() const { return fmt::format("hg(g={})", g_); }

}  // namespace wb
