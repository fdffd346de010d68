// Hard cases: every BSDF over extreme roughness, IOR and incidence, including
// wi exactly on the normal, on the horizon and below it. No sample weight or
// pdf may be NaN, Inf, negative or absurd, and eval/pdf at arbitrary
// directions stay finite and non-negative.
#include "bsdf_test_cases.h"
#include "renderer/warps/warps.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::test;

namespace {

std::vector<BSDFCase> sweep_cases() {
    std::vector<BSDFCase> cases = {{"diffuse", {}}, {"mirror", {}}, {"twosided", {}}};
    const char* alphas[] = {"1e-4", "1e-3", "0.01", "0.05", "0.1", "0.3", "0.6", "1"};
    const char* iors[] = {"1.0001", "1.01", "1.33", "1.5", "2.4"};
    for (const char* ior : iors) cases.push_back({"dielectric", {{"int_ior", ior}, {"ext_ior", "1"}}});
    for (const char* alpha : alphas) {
        cases.push_back({"microfacet", {{"alpha", alpha}}});
        for (const char* dist : {"beckmann", "ggx"})
            for (const char* visible : {"true", "false"}) {
                cases.push_back({"roughconductor", {{"distribution", dist}, {"alpha", alpha}, {"sample_visible", visible}}});
                for (const char* ior : iors)
                    cases.push_back({"roughdielectric",
                                     {{"distribution", dist},
                                      {"alpha", alpha},
                                      {"sample_visible", visible},
                                      {"int_ior", ior},
                                      {"ext_ior", "1"}}});
            }
    }
    return cases;
}

std::vector<Vector3f> hard_directions() {
    std::vector<Vector3f> dirs = {Vector3f(0, 0, 1), Vector3f(0, 0, -1), Vector3f(1, 0, 0),
                                  Vector3f(0.6f, 0.8f, 0.0f), Vector3f(0.6f, 0.8f, -1e-7f).normalized()};
    // theta_i from the sweep, from outside and mirrored to the inside.
    for (float theta : {0.0f, 30.0f, 60.0f, 80.0f, 85.0f, 89.0f, 89.9f}) {
        dirs.push_back(incident(theta));
        dirs.push_back(incident(180.0f - theta));
    }
    return dirs;
}

// The acceptance bound for weights; pdfs of alpha = 1e-4 lobes legitimately
// reach ~1/(pi alpha^2) ~ 3e7 (and more through refraction Jacobians), so
// densities are only required to be finite and non-negative.
constexpr float AbsurdWeight = 1e6f;

}  // namespace

TEST(BSDFStability, NoBadWeightsOrPdfs) {
    CapturedWarningsGuard quiet;
    long tried = 0;
    for (const BSDFCase& c : sweep_cases()) {
        const auto bsdf = c.create();
        for (const Vector3f& wi : hard_directions()) {
            int bad = 0;
            float worst = 0.0f;
            for_samples(*bsdf, wi, 300, [&](const Drawn& d) {
                ++tried;
                const bool ok = d.s.weight.allFinite() && (d.s.weight >= 0.0f).all() &&
                                d.s.weight.maxCoeff() <= AbsurdWeight && std::isfinite(d.s.pdf) && d.s.pdf >= 0.0f &&
                                (d.s.pdf > 0.0f || d.s.weight.isZero()) && d.rec.wo.allFinite();
                if (!ok) {
                    ++bad;
                    worst = d.s.weight.maxCoeff();
                }
            });
            EXPECT_EQ(bad, 0) << c.name() << " wi " << wi.transpose() << " weight " << worst;
        }
    }
    EXPECT_GT(tried, 1000000);
}

// Weight and pdf consistency (as in test_bsdf_consistency.cpp) holds over
// the whole sweep, up to the precision float allows at the extremes.
TEST(BSDFStability, SampleAgreesWithEvalAndPdfOverTheSweep) {
    CapturedWarningsGuard quiet;
    for (const BSDFCase& c : sweep_cases()) {
        const auto bsdf = c.create();
        for (const Vector3f& wi : hard_directions()) {
            int valid = 0, mismatched = 0;
            float worst = 0.0f;
            for_samples(*bsdf, wi, 300, [&](const Drawn& d) {
                if (d.s.pdf == 0.0f) return;
                ++valid;
                const float pdf = bsdf->pdf(d.rec);
                const Color3f expected = bsdf->eval(d.rec) * std::abs(d.rec.wo.z()) / d.s.pdf;
                const float err = std::max(relative_difference(pdf, d.s.pdf), relative_difference(expected, d.s.weight));
                worst = std::max(worst, err);
                if (err > 1e-4f) ++mismatched;
            });
            EXPECT_EQ(mismatched, 0) << c.name() << " wi " << wi.transpose() << " of " << valid << " worst " << worst;
        }
    }
}

TEST(BSDFStability, EvalAndPdfAreFiniteEverywhere) {
    CapturedWarningsGuard quiet;
    for (const BSDFCase& c : sweep_cases()) {
        const auto bsdf = c.create();
        for (const Vector3f& wi : hard_directions()) {
            PCG32 rng(9, 4);
            for (int i = 0; i < 200; ++i) {
                const BSDFQuery rec(wi, warp::square_to_uniform_sphere(Point2f(rng.next_float(), rng.next_float())));
                const Color3f f = bsdf->eval(rec);
                const float p = bsdf->pdf(rec);
                ASSERT_TRUE(f.allFinite() && (f >= 0.0f).all()) << c.name() << " " << rec.wo.transpose();
                ASSERT_TRUE(std::isfinite(p) && p >= 0.0f) << c.name() << " " << rec.wo.transpose();
            }
        }
    }
}
