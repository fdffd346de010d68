// The half vector at grazing angles: float directions are unit only to a few
// ulps, and the plain float formula turned that into a 1e-4 bias of the
// microfacet pdf at 89 degrees (docs/validation.md). These tests pin the
// robust computation down.
#include "bsdf_test_cases.h"
#include "renderer/bsdfs/fresnel.h"
#include "renderer/bsdfs/half_vector.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::test;

namespace {

using Vector3d = Eigen::Vector3d;

// A float incident direction at theta degrees, as the suite builds it.
Vector3f grazing(float theta_deg) { return spherical_direction(deg_to_rad(theta_deg), 0.0f).normalized(); }

// ∫ pdf(wi, wo) dωo of a rough conductor, by importance sampling the exact
// (double) Beckmann reflection lobe of the unit direction of wi: the mean of
// pdf_float / pdf_exact. Its standard error is printed by the caller's failure.
double conductor_pdf_integral(const BSDF& bsdf, const Vector3f& wi, double alpha, int samples) {
    const Vector3d wi_d = wi.cast<double>().normalized();
    PCG32 rng(3, 5);
    double sum = 0;
    for (int i = 0; i < samples; ++i) {
        // Walter et al. 2007, eq. 28, in double.
        const double tan2 = -alpha * alpha * std::log1p(-double(rng.next_float()));
        const double phi = 2 * M_PI * rng.next_float();
        const double cos_h = 1 / std::sqrt(1 + tan2), sin_h = std::sqrt(tan2) * cos_h;
        const Vector3d h(sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h);
        const Vector3d wo = 2 * wi_d.dot(h) * h - wi_d;
        if (wo.z() <= 0) continue;
        const double d = std::exp(-tan2 / (alpha * alpha)) / (M_PI * alpha * alpha * std::pow(cos_h, 4));
        const double exact = d * cos_h / (4 * wo.dot(h));
        sum += bsdf.pdf(BSDFQuery(wi, wo.cast<float>())) / exact;
    }
    return sum / samples;
}

}  // namespace

TEST(HalfVector, DoesNotDependOnTheLengthOfItsInputs) {
    const Vector3f wi = grazing(89.0f), wo(-wi.x() + 2e-5f, 1e-5f, wi.z());
    const HalfVector unit = half_vector(wi, wo);
    for (float scale : {1.0f + 1.2e-7f, 1.0f - 6e-8f, 3.0f}) {
        const HalfVector scaled = half_vector(wi * scale, wo);
        EXPECT_LT((scaled.h - unit.h).norm(), 1e-6f) << scale;
        EXPECT_NEAR(scaled.wo_h, unit.wo_h, 1e-6f * unit.wo_h) << scale;
    }
    // Reflection: the two cosines are the same number.
    EXPECT_NEAR(unit.wi_h, unit.wo_h, 1e-6f * unit.wo_h);
    EXPECT_NEAR(unit.projected_sum, 2 * unit.wo_h, 1e-6f * unit.wo_h);
    // Refraction: h ∝ wi + eta wo on the +z side; projected_sum = |wi + eta wo|.
    const Vector3f t = Vector3f(-0.3f, 0.1f, -0.9486833f).normalized();
    const HalfVector r = half_vector(wi, t, 1.5f);
    EXPECT_GT(r.h.z(), 0.0f);
    EXPECT_NEAR(std::abs(r.projected_sum), (wi + 1.5f * t).norm(), 1e-6f);
    EXPECT_FALSE(half_vector(wi, -wi).valid());
}

// The rough conductor's pdf integrates to one at 89 degrees: the float
// formula gave 1.00005 (0.99979 for the suite's wi) for alpha 1e-3.
TEST(HalfVector, GrazingMicrofacetPdfIntegratesToOne) {
    for (float theta : {85.0f, 89.0f, 89.5f}) {
        const BSDFCase c{"roughconductor", {{"distribution", "beckmann"}, {"alpha", "0.001"}, {"sample_visible", "false"}}};
        const double integral = conductor_pdf_integral(*c.create(), grazing(theta), 1e-3, 200000);
        EXPECT_NEAR(integral, 1.0, 1e-5) << "theta " << theta;
    }
}

// 1 - F of a refraction from both cosines is symmetric under swapping the
// sides and agrees with Snell's form where that is well conditioned.
TEST(Fresnel, PairFormIsSymmetricAndMatchesSnell) {
    const float eta = 1.5f;
    for (float cos_i : {0.05f, 0.3f, 0.7f, 1.0f}) {
        const FresnelResult snell = fresnel_dielectric(cos_i, eta);
        const float pair = fresnel_transmittance_pair(cos_i, snell.cos_theta_t, eta);
        EXPECT_NEAR(pair, 1 - snell.reflectance, 1e-6f) << cos_i;
        EXPECT_NEAR(fresnel_transmittance_pair(snell.cos_theta_t, cos_i, 1 / eta), pair, 1e-6f) << cos_i;
        // Coming back from inside along the refracted direction: the same F,
        // up to the float rounding of cos_t itself, which moves F by 2.0e-6
        // at cos_i 0.05 (F of the rounded cos_t, to 30 digits: 0.7521325 vs
        // 0.7521305; fresnel_dielectric gives the former to 2e-8).
        EXPECT_NEAR(fresnel_dielectric(snell.cos_theta_t, eta).reflectance, snell.reflectance, 3e-6f) << cos_i;
    }
}

// Refraction out of a denser medium a hair inside the critical angle: the
// pair form keeps f(wi, wo) eta^2 = f(wo, wi) where Snell's cos_t cancels
// (1 - F was 20 % off at 89 degrees, found by `warpbench check`). 1e-3, not
// float epsilon: with wi.h ~ 7e-4, the float rounding of h alone (3e-8) moves
// 1 - F ∝ wi.h by 5e-5 and D of an alpha 0.01 lobe by 2e-5.
TEST(Fresnel, RoughRefractionStaysReciprocalAtTheCriticalAngle) {
    for (const char* dist : {"beckmann", "ggx"}) {
        const BSDFCase c{"roughdielectric", {{"distribution", dist}, {"alpha", "0.01"}, {"sample_visible", "false"}}};
        const auto bsdf = c.create();
        int refracted = 0;
        for_samples(*bsdf, grazing(89.0f), 20000, [&](const Drawn& d) {
            if (d.s.pdf == 0.0f || d.rec.lobe != Lobe::GlossyTransmission) return;
            ++refracted;
            const Color3f forward = bsdf->eval(d.rec) * sqr(d.rec.eta);
            const Color3f reverse = bsdf->eval(BSDFQuery(d.rec.wo, d.rec.wi));
            EXPECT_LT(relative_difference(forward.maxCoeff(), reverse.maxCoeff()), 1e-3f) << c.name() << " wo " << d.rec.wo.transpose();
        });
        EXPECT_GT(refracted, 1000) << c.name();
    }
}
