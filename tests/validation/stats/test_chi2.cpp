#include "validation/stats/chi2.h"

#include "validation/stats/special_functions.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <mutex>
#include <set>
#include <numbers>

using namespace wb::stats;

namespace {

constexpr double Pi = std::numbers::pi;

Sample uniform_square(wb::IndependentSampler& s) {
    const wb::Point2f u = s.next_2d();
    return {Vec3(u.x(), u.y(), 0)};
}
double unit_pdf(const Vec3&) { return 1.0; }

Chi2Config small_config(uint64_t seed, uint64_t samples = 20000, int res = 10) {
    Chi2Config c;
    c.samples = samples;
    c.res_x = c.res_y = res;
    c.seed = seed;
    return c;
}

// Von Mises-Fisher distribution on the sphere around c with concentration
// kappa (Wood 1994): w = cos theta' = 1 + log(u + (1 - u) e^{-2 kappa}) / kappa,
// pdf = kappa / (2 pi (1 - e^{-2 kappa})) exp(-kappa (1 - c.d)).
struct VonMisesFisher {
    Vec3 c;
    double kappa;

    Sample sample(wb::IndependentSampler& s) const {
        const double u1 = s.rng().next_double(), u2 = s.rng().next_double();
        // 1 - w, computed without cancellation.
        const double one_minus_w = -std::log(u1 + (1 - u1) * std::exp(-2 * kappa)) / kappa;
        const double sin_theta = std::sqrt(std::max(0.0, one_minus_w * (2 - one_minus_w)));
        Vec3 a = std::abs(c.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
        const Vec3 e1 = c.cross(a).normalized(), e2 = c.cross(e1);
        const double phi = 2 * Pi * u2;
        return {(1 - one_minus_w) * c + sin_theta * (std::cos(phi) * e1 + std::sin(phi) * e2)};
    }
    double pdf(const Vec3& d) const {
        const double one_minus_cos = (d.normalized() - c).squaredNorm() / 2;
        return kappa / (2 * Pi * -std::expm1(-2 * kappa)) * std::exp(-kappa * one_minus_cos);
    }
};

}  // namespace

TEST(Chi2, AcceptsACorrectSamplerAndRejectsAWrongPdf) {
    const auto square = make_square_domain();
    const Chi2Result ok = chi2_test(uniform_square, unit_pdf, *square, small_config(3));
    EXPECT_TRUE(ok.accepted) << ok.reason;
    EXPECT_EQ(ok.dof, 99);
    EXPECT_NEAR(ok.integral, 1.0, 1e-9);
    // A density that tilts by 10% across the square.
    const Chi2Result wrong = chi2_test(uniform_square, [](const Vec3& p) { return 0.95 + 0.1 * p.x(); }, *square,
                                       small_config(3, 400000));
    EXPECT_FALSE(wrong.accepted);
    EXPECT_LT(wrong.p_value, 1e-6);
    EXPECT_NE(wrong.reason.find("chi2"), std::string::npos);
}

TEST(Chi2, RejectionRateOfACorrectSamplerIsTheSignificance) {
    const auto square = make_square_domain();
    int rejected = 0;
    double p_sum = 0;
    const int runs = 300;
    for (int seed = 0; seed < runs; ++seed) {
        const Chi2Result r = chi2_test(uniform_square, unit_pdf, *square, small_config(seed, 5000, 8));
        rejected += !r.accepted;
        p_sum += r.p_value;
    }
    // Binomial(300, 0.01): mean 3; p-values uniform: mean 0.5 +- 0.017.
    EXPECT_LE(rejected, 9);
    EXPECT_NEAR(p_sum / runs, 0.5, 0.06);
}

TEST(Chi2, PoolsCellsWithSmallExpectationInSortedOrder) {
    // Expected 1, 2, 3 form one pool of 6; 4 + 7 cannot stay separate since
    // 4 < 5: sorted order 1, 2, 3, 4, 7, 10 gives pools {1,2,3}, {4,7}, {10}.
    const std::vector<double> expected = {10, 1, 7, 3, 2, 4, 0};
    const std::vector<double> observed = {12, 0, 7, 4, 2, 3, 0};
    const PooledStatistic s = pooled_chi2_statistic(observed, expected, 5);
    EXPECT_EQ(s.terms, 3);
    EXPECT_EQ(s.pooled_cells, 5);
    EXPECT_NEAR(s.statistic, 0.0 / 6 + 1.0 / 11 + 4.0 / 10, 1e-12);
    // A remainder joins the last pool: 1, 5, 0.5 -> sorted 0.5, 1, 5 -> {0.5,1,5}.
    const PooledStatistic r = pooled_chi2_statistic({1, 5, 0}, {1, 5, 0.5}, 5);
    EXPECT_EQ(r.terms, 1);
    EXPECT_EQ(r.pooled_cells, 3);
    EXPECT_NEAR(r.statistic, wb::sqr(6 - 6.5) / 6.5, 1e-12);
}

TEST(Chi2, HardFailuresCarryTheirReason) {
    const auto square = make_square_domain();
    const Chi2Config config = small_config(1);
    auto reason_of = [&](const SampleFunction& s, const PdfFunction& p) {
        const Chi2Result r = chi2_test(s, p, *square, config);
        EXPECT_FALSE(r.accepted);
        EXPECT_EQ(r.p_value, 0.0);
        return r.reason;
    };
    auto with_one_bad = [](Vec3 bad) {
        return [bad](wb::IndependentSampler& s) {
            Sample x = uniform_square(s);
            return x.point.x() < 1e-4 ? Sample{bad} : x;
        };
    };
    EXPECT_NE(reason_of(with_one_bad(Vec3(NAN, 0.5, 0)), unit_pdf).find("NaN/Inf"), std::string::npos);
    EXPECT_NE(reason_of(with_one_bad(Vec3(1.5, 0.5, 0)), unit_pdf).find("outside the domain"), std::string::npos);
    EXPECT_NE(reason_of(uniform_square, [](const Vec3& p) { return p.x() > 0.9 ? NAN : 1.0; }).find("pdf is nan"),
              std::string::npos);
    EXPECT_NE(reason_of(uniform_square, [](const Vec3& p) { return p.x() > 0.9 ? -1.0 : 1.0; }).find("pdf is negative"),
              std::string::npos);
    EXPECT_NE(reason_of(uniform_square, [](const Vec3& p) { return p.x() < 0.5 ? 2.0 : 0.0; }).find("expected count is zero"),
              std::string::npos);
    EXPECT_NE(reason_of(uniform_square, [](const Vec3&) { return 0.98; }).find("integrates to"), std::string::npos);
    auto negative_weight = [](wb::IndependentSampler& s) {
        Sample x = uniform_square(s);
        x.weight = -1;
        return x;
    };
    EXPECT_NE(reason_of(negative_weight, unit_pdf).find("negative weight"), std::string::npos);
}

TEST(Chi2, AbsorbedSamplesAreACategoryOfTheirOwn) {
    const auto square = make_square_domain();
    auto leaky = [](wb::IndependentSampler& s) {
        return s.next_1d() < 0.3f ? Sample::absorbed_sample() : uniform_square(s);
    };
    const Chi2Result ok = chi2_test(leaky, [](const Vec3&) { return 0.7; }, *square, small_config(5));
    EXPECT_TRUE(ok.accepted) << ok.reason;
    EXPECT_NEAR(ok.observed_absorbed / ok.samples, 0.3, 0.02);
    EXPECT_NEAR(ok.expected_absorbed, 0.3 * ok.samples, 1e-6);
    const Chi2Result wrong = chi2_test(leaky, unit_pdf, *square, small_config(5));
    EXPECT_FALSE(wrong.accepted);
    EXPECT_NE(wrong.reason.find("integrates to"), std::string::npos);
}

TEST(Chi2, SameResultWhateverTheThreadCount) {
    const auto sphere = make_sphere_domain();
    const VonMisesFisher vmf{Vec3(0, 0.6, 0.8), 3.0};
    auto sample = [&](wb::IndependentSampler& s) { return vmf.sample(s); };
    auto pdf = [&](const Vec3& d) { return vmf.pdf(d); };
    Chi2Config config = small_config(1, 300000, 16);
    config.res_x = 32;
    const Chi2Result many = chi2_test(sample, pdf, *sphere, config);
    Chi2Result one;
    {
        tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
        one = chi2_test(sample, pdf, *sphere, config);
    }
    EXPECT_TRUE(many.accepted) << many.reason;
    EXPECT_EQ(many.statistic, one.statistic);
    EXPECT_EQ(many.observed, one.observed);
    EXPECT_EQ(many.expected, one.expected);
}

// A batched sampler is called with sizes of every remainder (a loop
// unrolled by four whose tail is wrong must meet its tail), decided by the
// seed alone: the same sizes, in the same chunks, on one thread or many.
TEST(Chi2, BatchSizesVaryWithTheSeedAndNotTheThreads) {
    const auto square = make_square_domain();
    auto sizes_of_run = [&](uint64_t seed) {
        std::mutex m;
        std::multiset<size_t> sizes;
        SampleBatchFunction sample = [&](wb::IndependentSampler& s, size_t n, SampleColumns& out) {
            for (size_t i = 0; i < n; ++i) out.set(i, uniform_square(s));
            std::lock_guard lock(m);
            sizes.insert(n);
        };
        const Chi2Result r = chi2_test(sample, batched(unit_pdf), *square, small_config(seed, 300000));
        EXPECT_TRUE(r.accepted) << r.reason;
        return sizes;
    };
    const std::multiset<size_t> many = sizes_of_run(5);
    std::multiset<size_t> one;
    {
        tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
        one = sizes_of_run(5);
    }
    EXPECT_EQ(many, one);
    EXPECT_NE(many, sizes_of_run(6));
    std::set<size_t> remainders;
    for (size_t n : many) {
        EXPECT_GE(n, 1u);
        EXPECT_LE(n, 4096u);
        remainders.insert(n % 4);
    }
    EXPECT_EQ(remainders.size(), 4u) << "every n mod 4";
    EXPECT_GT(std::set<size_t>(many.begin(), many.end()).size(), many.size() / 2) << "sizes should vary";
}

TEST(Chi2, NarrowLobeNeedsTheWarpedDomain) {
    const Vec3 c = Vec3(0.2, -0.4, 0.7).normalized();
    const VonMisesFisher vmf{c, 1e6};
    auto sample = [&](wb::IndependentSampler& s) { return vmf.sample(s); };
    Chi2Config config = small_config(2, 200000, 20);
    config.res_x = 40;

    // In (phi, cos theta) the lobe falls into one cell, narrower than any
    // reasonable integration rule's spacing: the plain grid cannot test it.
    const Chi2Result plain = chi2_test(sample, [&](const Vec3& d) { return vmf.pdf(d); }, *make_sphere_domain(), config);
    EXPECT_FALSE(plain.accepted);

    // Warped around the centre with k = 1 / kappa, it is spread over the grid.
    const auto warped = make_warped_sphere_domain(c, 1 / vmf.kappa);
    const Chi2Result ok = chi2_test(sample, [&](const Vec3& d) { return vmf.pdf(d); }, *warped, config);
    EXPECT_TRUE(ok.accepted) << ok.reason;
    EXPECT_GT(ok.dof, 600);
    const VonMisesFisher wider{c, 0.95e6};
    const Chi2Result wrong = chi2_test(sample, [&](const Vec3& d) { return wider.pdf(d); }, *warped, config);
    EXPECT_FALSE(wrong.accepted);
    EXPECT_LT(wrong.p_value, 1e-6);
}

TEST(Chi2, SplitDomainTestsTwoLobesInOpposingHemispheres) {
    const VonMisesFisher up{Vec3(0.3, 0, 0.9).normalized(), 2e4}, down{Vec3(0, -0.5, -0.8).normalized(), 1e5};
    auto sample = [&](wb::IndependentSampler& s) { return s.next_1d() < 0.25f ? up.sample(s) : down.sample(s); };
    auto pdf = [&](const Vec3& d) { return 0.25 * up.pdf(d) + 0.75 * down.pdf(d); };
    const auto split = make_split_sphere_domain(make_hemisphere_domain(up.c, 1 / up.kappa, true),
                                                make_hemisphere_domain(down.c, 1 / down.kappa, false));
    Chi2Config config = small_config(4, 200000, 20);
    config.res_x = 40;
    const Chi2Result ok = chi2_test(sample, pdf, *split, config);
    EXPECT_TRUE(ok.accepted) << ok.reason;
    auto wrong_mix = [&](const Vec3& d) { return 0.27 * up.pdf(d) + 0.73 * down.pdf(d); };
    EXPECT_FALSE(chi2_test(sample, wrong_mix, *split, config).accepted);
}

// A density with an outline that crosses cells obliquely (a tilted square
// inside the unit square, as a light's outline crosses the chart): with
// resolve_edges the outline cells get the edge-resolving rule, with a
// fraction of the cubature's evaluations and the same verdict.
TEST(Chi2, ResolvingEdgesIntegratesAnOutlineAccuratelyAndCheaply) {
    // The square of side 0.5 centred on (0.5, 0.5), turned by 30 degrees.
    const double angle = Pi / 6, c = std::cos(angle), s = std::sin(angle), half = 0.25;
    auto local = [&](double x, double y) { return std::pair{c * (x - 0.5) + s * (y - 0.5), -s * (x - 0.5) + c * (y - 0.5)}; };
    auto sample = [&](wb::IndependentSampler& sampler) {
        const wb::Point2f u = sampler.next_2d();
        const double a = (2 * u.x() - 1) * half, b = (2 * u.y() - 1) * half;
        return Sample{Vec3(0.5 + c * a - s * b, 0.5 + s * a + c * b, 0)};
    };
    auto pdf = [&](const Vec3& p) {
        const auto [a, b] = local(p.x(), p.y());
        return std::abs(a) < half && std::abs(b) < half ? 1 / (4 * half * half) : 0.0;
    };
    const auto square = make_square_domain();
    Chi2Config config = small_config(5, 1'000'000, 20);
    const Chi2Result cubature = chi2_test(sample, pdf, *square, config);
    config.resolve_edges = true;
    const Chi2Result edges = chi2_test(sample, pdf, *square, config);
    EXPECT_TRUE(edges.accepted) << edges.reason;
    EXPECT_TRUE(cubature.accepted) << cubature.reason;
    EXPECT_GT(edges.edge_cells, 20);
    // The square's corners lose the chords between two lines' nodes
    // (EdgeIntegration.ResolvesACurvedOutlineUpToTheChordsBetweenNodes): 1.3e-5.
    EXPECT_NEAR(edges.integral, 1.0, 3e-5);
    EXPECT_LT(edges.pdf_evaluations * 5, cubature.pdf_evaluations);
}
