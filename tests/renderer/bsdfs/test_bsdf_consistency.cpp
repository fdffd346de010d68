// Every correct BSDF: the sample weight is eval |cos| / pdf, the pdf that
// sample() reports is pdf(), reflection is reciprocal (refraction with its
// eta^2), and no more energy leaves than arrives.
#include "bsdf_test_cases.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::test;

namespace {

constexpr float Tolerance = 1e-4f;
constexpr int Samples = 2000;

}  // namespace

TEST(BSDFConsistency, SampleAgreesWithEvalAndPdf) {
    for (const BSDFCase& c : correct_cases()) {
        const auto bsdf = c.create();
        for (float theta : incidence_angles()) {
            int valid = 0, weight_mismatch = 0, pdf_mismatch = 0;
            for_samples(*bsdf, incident(theta), Samples, [&](const Drawn& d) {
                if (d.s.pdf == 0.0f) {
                    EXPECT_TRUE(d.s.weight.isZero()) << c.name();
                    return;
                }
                ++valid;
                ASSERT_TRUE(d.s.weight.allFinite() && (d.s.weight >= 0.0f).all()) << c.name() << " " << theta;
                ASSERT_TRUE(std::isfinite(d.s.pdf) && d.s.pdf > 0.0f) << c.name();
                EXPECT_NEAR(d.rec.wo.norm(), 1.0f, 1e-4f) << c.name();
                const float pdf = bsdf->pdf(d.rec);
                const Color3f expected = bsdf->eval(d.rec) * std::abs(d.rec.wo.z()) / d.s.pdf;
                if (relative_difference(pdf, d.s.pdf) > Tolerance) ++pdf_mismatch;
                if (relative_difference(expected, d.s.weight) > Tolerance) ++weight_mismatch;
            });
            EXPECT_EQ(pdf_mismatch, 0) << c.name() << " theta " << theta << " of " << valid;
            EXPECT_EQ(weight_mismatch, 0) << c.name() << " theta " << theta << " of " << valid;
        }
    }
}

TEST(BSDFConsistency, ReflectiveBSDFsSampleAboveTheSurface) {
    for (const BSDFCase& c : correct_cases()) {
        const auto bsdf = c.create();
        if (bsdf->has_transmission()) continue;
        int valid = 0;
        for_samples(*bsdf, incident(40.0f), 500, [&](const Drawn& d) {
            if (d.s.pdf == 0.0f) return;
            ++valid;
            EXPECT_GT(d.rec.wo.z(), 0.0f) << c.name();
        });
        EXPECT_GT(valid, 200) << c.name();
    }
}

TEST(BSDFConsistency, EvalIsReciprocal) {
    for (const BSDFCase& c : correct_cases()) {
        const auto bsdf = c.create();
        if (bsdf->is_delta()) continue;
        for (float theta : {30.0f, 70.0f, 89.0f, 140.0f, 179.0f}) {
            for_samples(*bsdf, incident(theta), 500, [&](const Drawn& d) {
                if (d.s.pdf == 0.0f || d.rec.measure != Measure::SolidAngle) return;
                const BSDFQuery reverse(d.rec.wo, d.rec.wi);
                // Radiance-mode refraction: f(wi, wo) eta^2 = f(wo, wi) (Veach 1997, eq. 5.14).
                // 1e-3: near grazing microfacets the float rounding of h alone
                // moves D and 1 - F by ~5e-5 (test_half_vector.cpp).
                const Color3f forward = bsdf->eval(d.rec) * sqr(d.rec.eta);
                const float tolerance = 1e-3f;
                EXPECT_LT(relative_difference(forward, bsdf->eval(reverse)), tolerance)
                    << c.name() << " theta " << theta << " wo " << d.rec.wo.transpose();
            });
        }
    }
}

// Near index matching the generalised half vector h ∝ wi + eta wo is a
// short difference (|wi + eta wo| ~ eta - 1 around the refracted pair), so
// any rounding of eta is amplified by 1 / (eta - 1): with 1/eta rounded to
// float, f(wo, wi) saw h tilted by 6e-6 rad at eta 1.01, which moved D of an
// alpha-1e-3 lobe by up to 0.2 % (the sweep's "inconsistent" cell). Worst
// relative difference at 5000 samples: 2.1e-3 before (eta rounded), 5e-7 after.
TEST(BSDFConsistency, EvalIsReciprocalForASharpLobeNearIndexMatching) {
    for (const char* dist : {"beckmann", "ggx"}) {
        const BSDFCase c{"roughdielectric", {{"distribution", dist}, {"alpha", "0.001"}, {"int_ior", "1.01"}}};
        const auto bsdf = c.create();
        for (float theta : {0.0f, 40.0f, 80.0f, 140.0f}) {
            float worst = 0;
            int refracted = 0;
            for_samples(*bsdf, incident(theta), 5000, [&](const Drawn& d) {
                if (d.s.pdf == 0.0f || d.rec.wi.z() * d.rec.wo.z() >= 0) return;
                ++refracted;
                const Color3f forward = bsdf->eval(d.rec) * sqr(d.rec.eta);
                worst = std::max(worst, relative_difference(forward, bsdf->eval(BSDFQuery(d.rec.wo, d.rec.wi))));
            });
            EXPECT_GT(refracted, 4000) << c.name() << " theta " << theta;
            EXPECT_LT(worst, 1e-5f) << c.name() << " theta " << theta;
        }
    }
}

// White furnace in importance terms: radiance-mode refraction out of a
// denser medium legitimately carries weights above 1 (the 1/eta^2 factor),
// so weights are multiplied by eta^2 before the bound is checked.
TEST(BSDFConsistency, NoEnergyIsCreated) {
    for (const BSDFCase& c : correct_cases()) {
        const auto bsdf = c.create();
        for (float theta : {0.0f, 45.0f, 80.0f, 135.0f}) {
            constexpr int N = 20000;
            Color3f sum = Color3f::Zero(), sum2 = Color3f::Zero();
            for_samples(*bsdf, incident(theta), N, [&](const Drawn& d) {
                const Color3f w = d.s.weight * sqr(d.rec.eta);
                sum += w;
                sum2 += w * w;
            });
            const Color3f mean = sum / N;
            const Color3f sigma = ((sum2 / N - mean * mean).max(0.0f) / N).sqrt();
            for (int ch = 0; ch < 3; ++ch)
                EXPECT_LE(mean[ch], 1.0f + 4.0f * sigma[ch] + 1e-5f) << c.name() << " theta " << theta;
        }
    }
}

// In importance terms (undoing the radiance scaling 1/eta^2) a smooth
// dielectric and a mirror conserve energy exactly: every weight is 1.
TEST(BSDFConsistency, SmoothInterfacesConserveEnergy) {
    for (const char* type : {"mirror", "dielectric"}) {
        const auto bsdf = create_bsdf(make_bsdf_node(type));
        for (float theta : {0.0f, 45.0f, 89.0f, 100.0f, 150.0f}) {
            if (!bsdf->has_transmission() && theta > 90.0f) continue;
            for_samples(*bsdf, incident(theta), 200, [&](const Drawn& d) {
                EXPECT_NEAR(d.s.weight.x() * sqr(d.rec.eta), 1.0f, 1e-5f) << type << " " << theta;
            });
        }
    }
}
