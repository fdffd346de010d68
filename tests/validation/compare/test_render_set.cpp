// Several renders of a test image (render_set.h): the Welch per-pixel test
// stays calibrated with a variance from K = 4 renders where a normal tail
// does not, and the block / image-mean tests (scale_tests.h) see biases the
// per-pixel test cannot.
#include "validation/compare/comparison.h"
#include "validation/compare/render_set.h"

#include <gtest/gtest.h>

#include <random>

namespace wb::compare {
namespace {

constexpr int Size = 32;

// K renders of a flat image of value 1 with per-pixel noise sigma (a
// rectangle of `bias` on top), and a reference with a known small variance.
struct Synthetic {
    std::vector<Image> renders;
    std::vector<std::string> names;
    Image reference;
};

Synthetic synthetic(int k, uint32_t seed, double sigma, double bias = 0, int bx = 0, int by = 0, int bsize = Size) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    Synthetic s;
    for (int r = 0; r < k; ++r) {
        Image image(Size, Size, RgbChannels);
        for (int y = 0; y < Size; ++y)
            for (int x = 0; x < Size; ++x)
                for (int c = 0; c < 3; ++c) {
                    const bool in_bias = x >= bx && x < bx + bsize && y >= by && y < by + bsize;
                    image.at(x, y, c) = float((1 + (in_bias ? bias : 0)) + sigma * normal(rng));
                }
        s.renders.push_back(image);
        s.names.push_back("render" + std::to_string(r));
    }
    std::vector<std::string> channels = RgbChannels;
    channels.insert(channels.end(), VarianceChannels.begin(), VarianceChannels.end());
    s.reference = Image(Size, Size, channels);
    const double reference_sigma = 0.01;
    for (int y = 0; y < Size; ++y)
        for (int x = 0; x < Size; ++x)
            for (int c = 0; c < 3; ++c) {
                s.reference.at(x, y, c) = float(1 + reference_sigma * normal(rng));
                s.reference.at(x, y, 3 + c) = float(reference_sigma * reference_sigma);
            }
    return s;
}

TEST(RenderSet, MeanAndVarianceOfTheMean) {
    Image a(1, 1, RgbChannels), b(1, 1, RgbChannels);
    a.set_color(0, 0, Color3f(1, 2, 3));
    b.set_color(0, 0, Color3f(3, 2, 5));
    const Image m = mean_of_renders({a, b}, {"a", "b"});
    EXPECT_FLOAT_EQ(m.at(0, 0, 0), 2);
    // sample variance 2 (of 1 and 3) over K = 2
    EXPECT_FLOAT_EQ(m.at(0, 0, 3), 1);
    EXPECT_FLOAT_EQ(m.at(0, 0, 4), 0);
    EXPECT_THROW(mean_of_renders({a}, {"a"}), InputError) << "one render has no spread";
    EXPECT_THROW(mean_of_renders({a, a, a}, {"a", "a", "a"}), InputError) << "identical renders: seed ignored";
    EXPECT_THROW(mean_of_renders({a, Image(2, 1, RgbChannels)}, {"a", "b"}), SizeMismatch);
}

TEST(RenderSet, WelchTailIsCalibratedWithFourRendersAndTheNormalTailIsNot) {
    size_t welch = 0, normal = 0, total = 0;
    for (uint32_t seed = 1; seed <= 10; ++seed) {
        const Synthetic s = synthetic(4, seed, 0.1);
        ImagePair pair = pair_of_renders(s.renders, s.names, s.reference, "reference");
        ZTestOptions options;
        options.neighbourhood_radius = 0;
        welch += size_t(z_test(pair, options).rejected_at_one_percent * 3 * Size * Size + 0.5);
        pair.test_dof = INFINITY;  // the plain z-test on the same numbers
        normal += size_t(z_test(pair, options).rejected_at_one_percent * 3 * Size * Size + 0.5);
        total += 3 * Size * Size;
    }
    const double welch_rate = double(welch) / double(total), normal_rate = double(normal) / double(total);
    // 30 720 pixel-channels: the binomial standard error at 1 % is 0.057 %.
    // Hsu's conservative dof (stats/welch.h): at most 1 % (0.46 % here: the
    // reference's variance, 1/25 of the test's, caps |t| where the 3-dof
    // estimate comes out small), and not blind.
    EXPECT_LT(welch_rate, 0.0115) << "Welch's t with 3 dof";
    EXPECT_GT(welch_rate, 0.003);
    EXPECT_GT(normal_rate, 0.04) << "a normal tail on a 3-dof variance rejects several times too often";
}

TEST(RenderSet, ScaleTestsRarelyRejectCorrectRenders) {
    int rejected = 0;
    const int trials = 100;
    for (uint32_t seed = 100; seed < 100 + trials; ++seed) {
        const Synthetic s = synthetic(8, seed, 0.1);
        const ZTestResult r = z_test(pair_of_renders(s.renders, s.names, s.reference, "reference"));
        ASSERT_EQ(r.scale_tests.size(), 2u);
        rejected += r.passed ? 0 : 1;
    }
    // alpha 0.01 over both scales: 1 expected in 100; 5 or more has p < 0.004.
    EXPECT_LE(rejected, 4);
}

TEST(RenderSet, TwoPercentEverywhereFailsTheImageMean) {
    const Synthetic s = synthetic(8, 7, 0.1, 0.02);
    const ZTestResult r = z_test(pair_of_renders(s.renders, s.names, s.reference, "reference"));
    EXPECT_FALSE(r.passed);
    EXPECT_GT(r.pass_fraction, 0.99) << "the per-pixel test alone does not see it";
    EXPECT_FALSE(r.scale_tests.back().passed) << r.reason;
    EXPECT_NE(r.reason.find("image mean"), std::string::npos) << r.reason;
}

TEST(RenderSet, FivePercentInOneSixteenBlockFailsTheBlockMeans) {
    const Synthetic s = synthetic(8, 8, 0.1, 0.05, 5, 9, 16);  // not aligned with the 8x8 grid
    const ZTestResult r = z_test(pair_of_renders(s.renders, s.names, s.reference, "reference"));
    EXPECT_FALSE(r.passed);
    ASSERT_EQ(r.scale_tests.front().block, 8);
    EXPECT_FALSE(r.scale_tests.front().passed) << r.reason;
    EXPECT_GE(r.scale_tests.front().worst_x, 0);
}

}  // namespace
}  // namespace wb::compare
