// The SIMD batches of BSDF::sample_n against one sample() per query: the
// same formulas, so the same choices, directions to the last bits of the
// SIMD sin/cos, and weights and pdfs to float precision.
#include "bsdf_test_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace wb {
namespace {

struct Worst {
    float direction = 0, weight = 0, pdf = 0;
};

Worst compare_batch_with_single(const BSDF& bsdf, const Vector3f& wi, size_t n) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::vector<float> u_lobe(n);
    std::vector<Point2f> u(n);
    for (size_t i = 0; i < n; ++i) {
        u_lobe[i] = uniform(rng);
        u[i] = {uniform(rng), uniform(rng)};
    }
    std::vector<BSDFQuery> batch(n, BSDFQuery(wi));
    std::vector<BSDFSample> batched(n);
    bsdf.sample_n(n, batch.data(), u_lobe.data(), u.data(), batched.data());
    Worst worst;
    auto relative = [](float a, float b) { return std::abs(a - b) / std::max(std::abs(b), 1e-30f); };
    for (size_t i = 0; i < n; ++i) {
        BSDFQuery single(wi);
        const BSDFSample s = bsdf.sample(single, u_lobe[i], u[i]);
        EXPECT_EQ(batched[i].pdf > 0, s.pdf > 0) << "sample " << i;
        EXPECT_EQ(batch[i].lobe, single.lobe) << "sample " << i;
        EXPECT_EQ(batch[i].eta, single.eta) << "sample " << i;
        if (!(s.pdf > 0) || !(batched[i].pdf > 0)) continue;
        // x, y and z^2: near the horizon z = sqrt(1 - x^2 - y^2) turns a
        // last-bit difference of x^2 + y^2 into 1e-4 of z.
        const Vector3f &a = batch[i].wo, &b = single.wo;
        worst.direction = std::max({worst.direction, std::abs(a.x() - b.x()), std::abs(a.y() - b.y()),
                                    std::abs(a.z() * a.z() - b.z() * b.z())});
        worst.weight = std::max(worst.weight, relative(batched[i].weight.x(), s.weight.x()));
        worst.pdf = std::max(worst.pdf, relative(batched[i].pdf, s.pdf));
    }
    return worst;
}

TEST(BsdfBatches, GgxConductorBatchIsTheSingleSample) {
    const auto bsdf = create_bsdf(make_bsdf_node("roughconductor", {{"alpha", "0.3"}, {"distribution", "ggx"}}));
    for (float theta : {0.0f, 30.0f, 60.0f, 89.0f, 120.0f}) {
        const Worst w = compare_batch_with_single(*bsdf, spherical_direction(deg_to_rad(theta), 0.3f), 1003);
        EXPECT_LE(w.direction, 2e-6f) << "theta " << theta;
        EXPECT_LE(w.weight, 1e-4f) << "theta " << theta;
        EXPECT_LE(w.pdf, 1e-3f) << "theta " << theta;
    }
}

TEST(BsdfBatches, AnisotropicGgxConductorBatchIsTheSingleSample) {
    const auto bsdf = create_bsdf(
        make_bsdf_node("roughconductor", {{"alpha_u", "0.05"}, {"alpha_v", "0.3"}, {"distribution", "ggx"}}));
    for (float theta : {0.0f, 60.0f, 85.0f}) {
        const Worst w = compare_batch_with_single(*bsdf, spherical_direction(deg_to_rad(theta), 0.6f), 1003);
        EXPECT_LE(w.direction, 2e-6f) << "theta " << theta;
        EXPECT_LE(w.weight, 1e-4f) << "theta " << theta;
        EXPECT_LE(w.pdf, 1e-3f) << "theta " << theta;
    }
}

// Beckmann's visible normals solve the slope in double lanes with xsimd's
// exp and erfc (last bits from glibc's); the Newton iterates of each lane are
// the one-sample loop's.
TEST(BsdfBatches, BeckmannConductorBatchIsTheSingleSample) {
    for (const char* alpha : {"0.01", "0.3", "1.0"}) {
        const auto bsdf = create_bsdf(make_bsdf_node("roughconductor", {{"alpha", alpha}, {"distribution", "beckmann"}}));
        for (float theta : {0.0f, 30.0f, 60.0f, 89.0f, 120.0f}) {
            const Worst w = compare_batch_with_single(*bsdf, spherical_direction(deg_to_rad(theta), 0.3f), 1003);
            EXPECT_LE(w.direction, 2e-6f) << "alpha " << alpha << " theta " << theta;
            EXPECT_LE(w.weight, 1e-4f) << "alpha " << alpha << " theta " << theta;
            EXPECT_LE(w.pdf, 1e-3f) << "alpha " << alpha << " theta " << theta;
        }
    }
}

// Both lobes, from outside and from inside (total internal reflection at
// 120 degrees for eta 1.5), both distributions, anisotropic included. The
// same lobe and eta for every sample; GGX's normals carry xsimd's last-bit
// sin/cos differences, which refraction and G1 of a grazing wo amplify
// (measured: directions 5.7e-6, weights 8.5e-4 relative at 89 degrees,
// pdfs below 1e-3), Beckmann's none of that (as the conductor's bounds).
TEST(BsdfBatches, RoughDielectricBatchIsTheSingleSample) {
    const std::vector<std::vector<std::pair<std::string, std::string>>> cases = {
        {{"alpha", "0.3"}, {"distribution", "beckmann"}},
        {{"alpha", "0.1"}, {"distribution", "ggx"}},
        {{"alpha_u", "0.05"}, {"alpha_v", "0.4"}, {"distribution", "ggx"}},
        {{"alpha", "0.5"}, {"distribution", "beckmann"}, {"int_ior", "1.0"}, {"ext_ior", "1.33"}},
    };
    for (const auto& params : cases) {
        const auto bsdf = create_bsdf(make_bsdf_node("roughdielectric", params));
        for (float theta : {0.0f, 30.0f, 60.0f, 89.0f, 120.0f, 150.0f}) {
            const Worst w = compare_batch_with_single(*bsdf, spherical_direction(deg_to_rad(theta), 0.3f), 1003);
            const bool ggx = bsdf->to_string().find("ggx") != std::string::npos;
            EXPECT_LE(w.direction, ggx ? 1e-5f : 2e-6f) << bsdf->to_string() << " theta " << theta;
            EXPECT_LE(w.weight, ggx ? 2e-3f : 1e-4f) << bsdf->to_string() << " theta " << theta;
            EXPECT_LE(w.pdf, 1e-3f) << bsdf->to_string() << " theta " << theta;
        }
    }
}

// eval_n and pdf_n against eval and pdf at random (wi, wo) pairs on the whole
// sphere (both lobes, both sides, the horizon and measure-0 queries included).
void expect_eval_pdf_batches_match(const BSDF& bsdf) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    auto direction = [&] { return spherical_direction(std::acos(1.0f - 2.0f * uniform(rng)), 2.0f * Pi * uniform(rng)); };
    std::vector<BSDFQuery> queries;
    for (int i = 0; i < 2003; ++i) queries.emplace_back(direction(), direction());
    queries[0].wo.z() = 0.0f;
    queries[1].measure = Measure::Discrete;
    queries[2].wi = Vector3f(0.0f, 0.0f, 1.0f);
    std::vector<Color3f> values(queries.size());
    std::vector<float> pdfs(queries.size());
    bsdf.eval_n(queries.size(), queries.data(), values.data());
    bsdf.pdf_n(queries.size(), queries.data(), pdfs.data());
    auto close = [](float a, float b) { return std::abs(a - b) <= 1e-4f * std::max(std::abs(a), std::abs(b)) + 1e-30f; };
    for (size_t i = 0; i < queries.size(); ++i) {
        const Color3f f = bsdf.eval(queries[i]);
        EXPECT_TRUE(close(values[i].x(), f.x()) && close(values[i].z(), f.z()))
            << bsdf.to_string() << " query " << i << ": " << values[i].x() << " vs " << f.x();
        EXPECT_TRUE(close(pdfs[i], bsdf.pdf(queries[i]))) << bsdf.to_string() << " query " << i;
    }
}

// pdf_n of queries that share wi (above and below the surface) against pdf().
void expect_pdf_batch_of_one_wi_matches(const BSDF& bsdf) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (float theta : {20.0f, 70.0f, 150.0f}) {
        const Vector3f wi = spherical_direction(deg_to_rad(theta), 0.4f);
        std::vector<BSDFQuery> queries;
        for (int i = 0; i < 1001; ++i)
            queries.emplace_back(wi, spherical_direction(std::acos(1.0f - 2.0f * uniform(rng)), 2.0f * Pi * uniform(rng)));
        std::vector<float> pdfs(queries.size());
        bsdf.pdf_n(queries.size(), queries.data(), pdfs.data());
        for (size_t i = 0; i < queries.size(); ++i) {
            const float single = bsdf.pdf(queries[i]);
            EXPECT_LE(std::abs(pdfs[i] - single), 1e-4f * std::max(pdfs[i], single) + 1e-30f)
                << bsdf.to_string() << " theta " << theta << " query " << i << ": " << pdfs[i] << " vs " << single;
        }
    }
}

TEST(BsdfBatches, RoughBsdfEvalAndPdfBatchesAreTheSingleQuery) {
    for (const char* type : {"roughconductor", "roughdielectric"})
        for (const char* distribution : {"beckmann", "ggx"})
            for (const char* alpha : {"0.05", "0.5"})
                expect_eval_pdf_batches_match(
                    *create_bsdf(make_bsdf_node(type, {{"alpha", alpha}, {"distribution", distribution}})));
}

// sample_visible=false: the distribution's own normals (D(m) cos theta_m),
// whose samples fall below the horizon or face away from wi more often
// (no direction, no sample), for both distributions and an anisotropic GGX.
// The rough dielectric's lobe is widened by a factor of |wi.z| (Walter et
// al. 2007, sec. 5.3): its batches run the kernels when the queries share
// |wi.z| (here, and pdf_n below), the one-query loop otherwise (the mixed
// directions of expect_eval_pdf_batches_match).
TEST(BsdfBatches, PlainNormalSamplingBatchIsTheSingleSample) {
    const std::vector<std::vector<std::pair<std::string, std::string>>> cases = {
        {{"alpha", "0.3"}, {"distribution", "beckmann"}, {"sample_visible", "false"}},
        {{"alpha", "0.5"}, {"distribution", "ggx"}, {"sample_visible", "false"}},
        {{"alpha_u", "0.05"}, {"alpha_v", "0.4"}, {"distribution", "ggx"}, {"sample_visible", "false"}},
    };
    for (const char* type : {"roughconductor", "roughdielectric"})
        for (const auto& params : cases) {
            const auto bsdf = create_bsdf(make_bsdf_node(type, params));
            ASSERT_NE(bsdf->to_string().find("sample_visible=false"), std::string::npos) << bsdf->to_string();
            for (float theta : {0.0f, 30.0f, 60.0f, 89.0f, 120.0f}) {
                const Worst w = compare_batch_with_single(*bsdf, spherical_direction(deg_to_rad(theta), 0.3f), 1003);
                const bool ggx = bsdf->to_string().find("ggx") != std::string::npos;
                EXPECT_LE(w.direction, ggx ? 1e-5f : 2e-6f) << bsdf->to_string() << " theta " << theta;
                EXPECT_LE(w.weight, ggx ? 2e-3f : 1e-4f) << bsdf->to_string() << " theta " << theta;
                EXPECT_LE(w.pdf, 1e-3f) << bsdf->to_string() << " theta " << theta;
            }
            expect_eval_pdf_batches_match(*bsdf);
            expect_pdf_batch_of_one_wi_matches(*bsdf);
        }
}

// Nori's microfacet: Beckmann normals (no sin/cos difference beyond the
// warps') and the diffuse lobe; its eval and pdf.
TEST(BsdfBatches, NoriMicrofacetBatchIsTheSingleQuery) {
    for (const char* alpha : {"0.05", "0.3"}) {
        const auto bsdf = create_bsdf(make_bsdf_node("microfacet", {{"alpha", alpha}}));
        for (float theta : {0.0f, 60.0f, 89.0f, 120.0f}) {
            const Worst w = compare_batch_with_single(*bsdf, spherical_direction(deg_to_rad(theta), 0.3f), 1003);
            EXPECT_LE(w.direction, 2e-6f) << "alpha " << alpha << " theta " << theta;
            EXPECT_LE(w.weight, 1e-4f) << "alpha " << alpha << " theta " << theta;
            EXPECT_LE(w.pdf, 1e-3f) << "alpha " << alpha << " theta " << theta;
        }
        expect_eval_pdf_batches_match(*bsdf);
    }
}

TEST(BsdfBatches, DiffuseBatchIsTheSingleSample) {
    const auto bsdf = create_bsdf(make_bsdf_node("diffuse"));
    for (float theta : {0.0f, 60.0f, 120.0f}) {
        const Worst w = compare_batch_with_single(*bsdf, spherical_direction(deg_to_rad(theta), 0.3f), 1003);
        EXPECT_LE(w.direction, 4e-7f) << "theta " << theta;
        EXPECT_EQ(w.weight, 0.0f) << "theta " << theta;
    }
}

// sample_directions_n (the chi2 tests' columns, one wi) gives sample_n's
// directions bit for bit, and the same sampled flags and lobes: for the
// SIMD kernels without the weights, and for the default through sample_n.
TEST(BsdfBatches, SampledDirectionsAreTheBatchSamples) {
    const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> cases = {
        {"roughconductor", {{"alpha", "0.3"}, {"distribution", "ggx"}}},
        {"roughconductor", {{"alpha", "0.01"}, {"distribution", "beckmann"}}},
        {"roughconductor", {{"alpha", "0.3"}, {"distribution", "beckmann"}, {"sample_visible", "false"}}},
        {"roughdielectric", {{"alpha", "0.3"}, {"distribution", "beckmann"}}},
        {"roughdielectric", {{"alpha", "0.2"}, {"distribution", "ggx"}, {"sample_visible", "false"}}},
        {"microfacet", {{"alpha", "0.2"}}},
        {"diffuse", {}},
    };
    const size_t n = 1003;  // a short last group on every instruction set
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::vector<float> u_lobe(n), u_x(n), u_y(n);
    std::vector<Point2f> u(n);
    for (size_t i = 0; i < n; ++i) {
        u_lobe[i] = uniform(rng), u_x[i] = uniform(rng), u_y[i] = uniform(rng);
        u[i] = {u_x[i], u_y[i]};
    }
    for (const auto& [type, params] : cases) {
        const auto bsdf = create_bsdf(make_bsdf_node(type, params));
        for (float theta : {10.0f, 60.0f, 89.0f, 120.0f}) {
            const Vector3f wi = spherical_direction(deg_to_rad(theta), 0.3f);
            std::vector<BSDFQuery> recs(n, BSDFQuery(wi));
            std::vector<BSDFSample> samples(n);
            bsdf->sample_n(n, recs.data(), u_lobe.data(), u.data(), samples.data());
            std::vector<float> x(n), y(n), z(n);
            std::vector<uint8_t> sampled(n);
            std::vector<Lobe> lobe(n);
            bsdf->sample_directions_n(wi, n, {u_lobe.data(), u_x.data(), u_y.data()},
                                      {x.data(), y.data(), z.data(), sampled.data(), lobe.data()});
            size_t count = 0;
            for (size_t i = 0; i < n; ++i) {
                const bool expected = samples[i].pdf > 0 && recs[i].measure == Measure::SolidAngle;
                ASSERT_EQ(bool(sampled[i]), expected) << bsdf->to_string() << " theta " << theta << " sample " << i;
                if (!expected) continue;
                ++count;
                ASSERT_EQ(Vector3f(x[i], y[i], z[i]), recs[i].wo) << bsdf->to_string() << " theta " << theta << " sample " << i;
                ASSERT_EQ(lobe[i], recs[i].lobe) << bsdf->to_string() << " theta " << theta << " sample " << i;
            }
            // One-sided reflection samples nothing from below.
            if (wi.z() > 0 || bsdf->has_transmission()) EXPECT_GT(count, n / 4) << bsdf->to_string() << " theta " << theta;
            else EXPECT_EQ(count, 0u) << bsdf->to_string() << " theta " << theta;
        }
    }
}

}  // namespace
}  // namespace wb
