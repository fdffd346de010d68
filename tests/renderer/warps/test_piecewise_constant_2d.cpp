// The piecewise-constant 2D distribution (renderer/warps/piecewise_constant_2d.h):
// its density integrates to 1 and follows the weights, samples stay in the
// cell they chose (never in a zero row), sample_n (SIMD) equals sample(),
// and invert() undoes sample(). The statistical tests are the warp checks
// (tests/validation/checks/test_warp_checks.cpp).
#include "renderer/core/pcg32.h"
#include "renderer/core/simd_isa.h"
#include "renderer/warps/piecewise_constant_2d.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace wb::warp {
namespace piecewise_constant_2d_test {

PiecewiseConstant2D zero_rows() {
    // 3 x 4, rows 0 and 2 empty.
    return PiecewiseConstant2D({0, 0, 0, 1, 2, 3, 0, 0, 0, 4, 0, 5}, 3, 4);
}

TEST(PiecewiseConstant2D, DensityIsTheWeightOverTheMeanWeight) {
    const PiecewiseConstant2D d = zero_rows();
    EXPECT_DOUBLE_EQ(d.total(), 15.0);
    // Cell (1, 1): weight 2, mean weight 15 / 12.
    EXPECT_NEAR(d.pdf({0.5f, 0.3f}), 2.0f * 12.0f / 15.0f, 1e-6f);
    EXPECT_EQ(d.pdf({0.5f, 0.1f}), 0.0f);
    EXPECT_EQ(d.pdf({1.5f, 0.3f}), 0.0f);
    double integral = 0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 3; ++x) integral += d.pdf({(x + 0.5f) / 3, (y + 0.5f) / 4}) / 12.0;
    EXPECT_NEAR(integral, 1.0, 1e-6);
}

TEST(PiecewiseConstant2D, SamplesNeverLandInAnEmptyCell) {
    const PiecewiseConstant2D d = zero_rows();
    // Variates on and next to every CDF step, and the square's corners.
    for (float uy : {0.0f, 6.0f / 15.0f, std::nextafter(6.0f / 15.0f, 0.0f), 0.5f, OneMinusEpsilon})
        for (float ux : {0.0f, 1.0f / 6.0f, 0.5f, 4.0f / 9.0f, OneMinusEpsilon}) {
            float pdf = 0;
            const Point2f p = d.sample({ux, uy}, &pdf);
            EXPECT_GT(d.pdf(p), 0.0f) << ux << " " << uy << " -> " << p.transpose();
            EXPECT_EQ(pdf, d.pdf(p));
        }
}

// sample_n's SIMD lanes give sample()'s bits on every instruction set:
// random variates, every CDF step and the floats either side of it (where
// the guided walk moves and the point may need keeping in its cell), the
// square's corners, and variates outside [0, 1) (the binary search's
// lanes) and NaN; and invert() undoes sample().
TEST(PiecewiseConstant2D, BatchesAreOneAtATimeOnEveryInstructionSetAndInvertRoundTrips) {
    std::vector<float> w(7 * 5);
    for (size_t i = 0; i < w.size(); ++i) w[i] = float((i * 37) % 11);
    w[17] = 1e4f;
    const PiecewiseConstant2D d(w, 7, 5);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<Point2f> u = {{0, 0}, {OneMinusEpsilon, OneMinusEpsilon}, {0, OneMinusEpsilon}, {-0.25f, 0.5f},
                              {0.5f, 1.0f}, {1.5f, -1e-7f}, {nan, 0.5f}, {0.5f, nan}};
    std::vector<float> steps;
    for (int k = 0; k <= 200; ++k) {
        float pdf = 0;
        const Point2f corner = d.sample({float(k % 20) / 20, float(k / 20) / 10}, &pdf);
        for (float c : {d.invert(corner).x(), d.invert(corner).y()})
            for (float e : {std::nextafter(c, 0.0f), c, std::nextafter(c, 1.0f)}) steps.push_back(e);
    }
    for (size_t k = 0; k + 1 < steps.size(); k += 2) u.push_back({steps[k], steps[k + 1]});
    PCG32 rng(3, 1);
    while (u.size() < 3001) u.push_back({rng.next_float(), rng.next_float()});
    for (const simd::Isa isa : simd::available_isas()) {
        const simd::ScopedIsa forced(isa);
        std::vector<Point2f> batch(u.size());
        std::vector<float> pdf(u.size());
        d.sample_n(u.size(), u.data(), batch.data(), pdf.data());
        for (size_t i = 0; i < u.size(); ++i) {
            float one_pdf = 0;
            const Point2f one = d.sample(u[i], &one_pdf);
            const auto same = [](float a, float b) { return a == b || (a != a && b != b); };
            ASSERT_TRUE(same(one.x(), batch[i].x()) && same(one.y(), batch[i].y()) && same(one_pdf, pdf[i]))
                << simd::to_string(isa) << " u " << u[i].transpose() << ": one " << one.transpose() << " pdf " << one_pdf
                << ", batch " << batch[i].transpose() << " pdf " << pdf[i];
        }
    }
    for (size_t i = 8; i < u.size(); ++i) {
        const Point2f back = d.invert(d.sample(u[i]));
        EXPECT_NEAR(back.x(), u[i].x(), 2e-4f) << i;
        EXPECT_NEAR(back.y(), u[i].y(), 2e-4f) << i;
    }
}

TEST(PiecewiseConstant2D, BatchedDensitiesAreTheOneAtATimeDensitiesOnEveryInstructionSet) {
    const PiecewiseConstant2D d = zero_rows();
    // Cell edges (x = k/3, y = k/4), the square's sides, outside it, NaN,
    // then random points over [-0.1, 1.1]^2.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<Point2f> p = {{0, 0}, {1, 1}, {1.0f / 3, 0.25f}, {2.0f / 3, 0.75f}, {1, 0.5f}, {0.5f, 1},
                              {-1e-7f, 0.5f}, {0.5f, 1.0000001f}, {nan, 0.5f}, {0.5f, nan}, {3e9f, -3e9f}};
    PCG32 rng(5, 2);
    while (p.size() < 1003) p.push_back({1.2f * rng.next_float() - 0.1f, 1.2f * rng.next_float() - 0.1f});
    for (const simd::Isa isa : simd::available_isas()) {
        const simd::ScopedIsa forced(isa);
        std::vector<float> batch(p.size());
        d.pdf_n(p.size(), p.data(), batch.data());
        for (size_t i = 0; i < p.size(); ++i)
            ASSERT_EQ(batch[i], d.pdf(p[i])) << simd::to_string(isa) << " point " << p[i].transpose();
    }
}

TEST(PiecewiseConstant2D, AllZeroReportsPdfZeroAndBadWeightsAreRefused) {
    const PiecewiseConstant2D zero({0, 0, 0, 0}, 2, 2);
    float pdf = 1;
    zero.sample({0.3f, 0.7f}, &pdf);
    EXPECT_EQ(pdf, 0.0f);
    EXPECT_EQ(zero.pdf({0.3f, 0.7f}), 0.0f);
    EXPECT_THROW(PiecewiseConstant2D({1, -1}, 2, 1), std::invalid_argument);
    EXPECT_THROW(PiecewiseConstant2D({1, 1}, 3, 1), std::invalid_argument);
    const PiecewiseConstant2D one({5}, 1, 1);
    EXPECT_NEAR(one.pdf({0.2f, 0.9f}), 1.0f, 1e-7f);
}

// The guide table's walk finds find_interval's interval for every u: at
// and around every CDF entry (one float either side), in empty intervals
// (zero weights) and inside a spike's jump, at random, and outside [0, 1).
TEST(PiecewiseConstant2D, GuidedSearchIsTheBinarySearch) {
    const std::vector<std::vector<float>> cdfs = {
        {0.0f, 1.0f},
        {0.0f, 0.0f, 0.0f, 0.25f, 0.25f, 0.5f, 1.0f, 1.0f},
        {0.0f, 1e-4f, 2e-4f, 0.9997f, 0.9998f, 0.9999f, 1.0f},  // a sun in the third interval
        {0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1.0f}};
    PCG32 rng(3, 5);
    for (const auto& cdf : cdfs) {
        const int count = int(cdf.size()) - 1;
        std::vector<int> guide(static_cast<size_t>(count));
        build_guide(cdf.data(), count, guide.data());
        std::vector<float> us;
        for (float e : cdf)
            for (float u : {std::nextafter(e, -1.0f), e, std::nextafter(e, 2.0f)})
                if (u >= 0.0f && u < 1.0f) us.push_back(u);
        for (int k = 0; k < count; ++k) us.push_back(float(k) / float(count));
        for (int k = 0; k < 10000; ++k) us.push_back(rng.next_float());
        for (float u : {-0.5f, -0.0f, 1.0f, 1.5f, std::numeric_limits<float>::quiet_NaN()}) us.push_back(u);
        for (float u : us) ASSERT_EQ(find_guided(cdf.data(), count, guide.data(), u), find_interval(cdf.data(), count, u)) << u;
    }
}

}  // namespace piecewise_constant_2d_test
}  // namespace wb::warp
