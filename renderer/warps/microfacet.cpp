#include "renderer/warps/microfacet.h"

#include "renderer/core/one_lane.h"
#include "renderer/warps/beckmann_visible_formulas.h"
#include "renderer/warps/microfacet_formulas.h"

#include <fmt/format.h>

namespace wb {
namespace {

float sin2_of(const Vector3f& v) { return v.x() * v.x() + v.y() * v.y(); }

// Lambda(a) of Heitz 2014, eq. 71. The pdf of visible normals and G both
// need Lambda(wi), and a chi2 test (or a BSDF sampled for one wi) asks for
// the same wi again and again, between calls for wo: the last two values are
// kept per thread, most recent first, so that Lambda(wi) survives one
// Lambda(wo). Bitwise the same values.
struct CachedLambdaOfA {
    double operator()(double a) const {
        struct Entry {
            double a = -1;
            double value = 0;
        };
        thread_local Entry recent[2];
        if (recent[0].a == a) return recent[0].value;
        if (recent[1].a == a) {
            std::swap(recent[0], recent[1]);
            return recent[0].value;
        }
        recent[1] = recent[0];
        recent[0] = {a, formula::beckmann_lambda_of_a(a)};
        return recent[0].value;
    }
};

}  // namespace

const char* to_string(MicrofacetType type) { return type == MicrofacetType::Beckmann ? "beckmann" : "ggx"; }

float MicrofacetDistribution::D(const Vector3f& m) const {
    return formula::microfacet_D(simd::one_lane(m), alpha_u_, alpha_v_, type_ == MicrofacetType::Beckmann);
}

float MicrofacetDistribution::Lambda(const Vector3f& v) const {
    // Anisotropic Lambda is the isotropic one at the roughness alpha(phi_v)
    // of v's azimuth (Heitz 2014, sec. 5, anisotropic shape-invariant distributions):
    //   alpha(phi)^2 = cos^2 phi au^2 + sin^2 phi av^2.
    if (type_ == MicrofacetType::GGX) return formula::ggx_lambda(simd::one_lane(v), alpha_u_, alpha_v_);
    return formula::beckmann_lambda(simd::one_lane(v), alpha_u_, alpha_v_, CachedLambdaOfA{});
}

float MicrofacetDistribution::exact_G1(const Vector3f& v, const Vector3f& m) const {
    return formula::exact_G1(simd::one_lane(v), simd::one_lane(m), alpha_u_, alpha_v_, type_ == MicrofacetType::Beckmann,
                             CachedLambdaOfA{});
}

float MicrofacetDistribution::G1(const Vector3f& v, const Vector3f& m) const {
    return formula::reported_G1(simd::one_lane(v), simd::one_lane(m), alpha_u_, alpha_v_, type_ == MicrofacetType::Beckmann,
                                g1_ == SmithG1::WalterRational, CachedLambdaOfA{});
}

float MicrofacetDistribution::G(const Vector3f& wi, const Vector3f& wo, const Vector3f& m) const {
    return G1(wi, m) * G1(wo, m);
}

Vector3f MicrofacetDistribution::sample(const Point2f& u) const {
    const simd::Vec3<float> m = formula::microfacet_sample(simd::one_lane(u), alpha_u_, alpha_v_,
                                                           type_ == MicrofacetType::Beckmann);
    return {m.x, m.y, m.z};
}

float MicrofacetDistribution::pdf(const Vector3f& m) const { return m.z() > 0.0f ? D(m) * m.z() : 0.0f; }

Point2f MicrofacetDistribution::invert(const Vector3f& m) const {
    const float sin2 = sin2_of(m);
    const float tan2 = sin2 / (m.z() * m.z());
    // sample() backwards: the unstretched azimuth is that of (m_x / au, m_y / av),
    // and alpha(phi')^2 = sin^2 / (m_x^2 / au^2 + m_y^2 / av^2).
    float a2 = alpha_u_ * alpha_u_;
    float phi = std::atan2(m.y(), m.x());
    if (!isotropic()) {
        const float x = m.x() / alpha_u_, y = m.y() / alpha_v_;
        phi = std::atan2(y, x);
        if (sin2 > 0.0f) a2 = sin2 / (x * x + y * y);
    }
    const float ux = type_ == MicrofacetType::Beckmann ? -std::expm1(-tan2 / a2) : tan2 / (a2 + tan2);
    if (phi < 0.0f) phi += 2.0f * Pi;
    return {ux, phi * Inv2Pi};
}

Vector3f MicrofacetDistribution::sample_visible(const Vector3f& wi, const Point2f& u) const {
    return type_ == MicrofacetType::GGX ? sample_visible_ggx(wi, u) : sample_visible_beckmann(wi, u);
}

float MicrofacetDistribution::pdf_visible(const Vector3f& wi, const Vector3f& m) const {
    return formula::microfacet_pdf_visible(simd::one_lane(wi), simd::one_lane(m), alpha_u_, alpha_v_,
                                           type_ == MicrofacetType::Beckmann, CachedLambdaOfA{});
}

Vector3f MicrofacetDistribution::sample_visible_beckmann(const Vector3f& wi, const Point2f& u) const {
    thread_local formula::RecentSlopeNormaliser<double> normaliser;
    return simd::eigen_vector(
        formula::beckmann_sample_visible(simd::one_lane(wi), simd::one_lane(u), alpha_u_, alpha_v_, normaliser));
}

Vector3f MicrofacetDistribution::sample_visible_ggx(const Vector3f& wi, const Point2f& u) const {
    return simd::eigen_vector(formula::ggx_sample_visible(simd::one_lane(wi), simd::one_lane(u), alpha_u_, alpha_v_));
}

std::string MicrofacetDistribution::to_string() const {
    if (isotropic()) return fmt::format("{}(alpha={})", wb::to_string(type_), alpha_u_);
    return fmt::format("{}(alpha_u={}, alpha_v={})", wb::to_string(type_), alpha_u_, alpha_v_);
}

}  // namespace wb
