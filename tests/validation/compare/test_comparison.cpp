#include "validation/compare/comparison.h"
#include "validation/compare/error_maps.h"
#include "validation/stats/normal.h"
#include "validation/stats/special_functions.h"

#include "synthetic_render.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wb::compare {
namespace {

using wb::testing::render_synthetic;
using wb::testing::SyntheticScene;

Image constant_image(int w, int h, float value) {
    Image image(w, h, RgbChannels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image.set_color(x, y, Color3f::Constant(value));
    return image;
}

TEST(Normal, TwoSidedTails) {
    EXPECT_NEAR(stats::normal_two_sided(1.959963984540054), 0.05, 1e-12);
    EXPECT_NEAR(stats::normal_two_sided(-1.0), 0.3173105078629141, 1e-12);
    EXPECT_DOUBLE_EQ(stats::normal_two_sided(0.0), 1.0);
    // erfc keeps the digits far in the tail, where 1 - erf would give 0.
    EXPECT_NEAR(stats::normal_two_sided(10.0) / 1.5239706e-23, 1.0, 1e-6);
    EXPECT_EQ(stats::normal_two_sided(std::nan("")), 0.0);
}

// The significance is the stats module's Sidak level over all pixel-channels.
TEST(ZTest, SignificanceIsSidakOverPixelChannels) {
    const ZTestResult r = z_test(ImagePair(constant_image(100, 50, 0.5f), constant_image(100, 50, 0.5f)));
    EXPECT_EQ(r.pixel_channels, 15000u);
    EXPECT_DOUBLE_EQ(r.significance, stats::sidak_significance(0.01, 15000));
    EXPECT_NEAR(1.0 - std::pow(1.0 - r.significance, 15000), 0.01, 1e-12);
}

TEST(Metrics, MatchPbrtDefinitions) {
    Image test = constant_image(2, 1, 1.0f), reference = constant_image(2, 1, 1.0f);
    test.set_color(1, 0, {2.0f, 1.0f, 1.0f});
    reference.set_color(0, 0, {0.0f, 1.0f, 1.0f});
    const ImageMetrics m = compute_metrics(ImagePair(test, reference));
    // Pixel-channel errors: +1 (ref 0), 0, 0, +1 (ref 1), 0, 0.
    EXPECT_NEAR(m.relmse, (1.0 / (0.01 * 0.01) + 1.0 / (1.01 * 1.01)) / 6.0, 1e-9);
    EXPECT_NEAR(m.mse, 2.0 / 6.0, 1e-12);
    EXPECT_NEAR(m.mae, 2.0 / 6.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.max_abs_error, 1.0);
    EXPECT_NEAR(m.mean_luminance_test, (1.0 + luminance(Color3f(2, 1, 1))) / 2.0, 1e-6);
}

// Against a reference as noisy as the test, pbrt's relMSE counts both
// images' noise (about twice the test's own error); taking the reference's
// variance out leaves the test's error against the truth.
TEST(Metrics, ReferenceNoiseTakenOutLeavesTheTestsOwnError) {
    testing::SyntheticScene noisy;
    noisy.noise = 1.0f;
    testing::SyntheticScene exact;
    exact.noise = 0.0f;
    const Image truth = testing::render_synthetic(exact, 64, 9);
    const Image test = testing::render_synthetic(noisy, 16, 1);
    const Image reference = testing::render_synthetic(noisy, 16, 2);

    const double own_error = compute_metrics(ImagePair(test, truth)).relmse;
    const ImageMetrics m = compute_metrics(ImagePair(test, reference));
    ASSERT_TRUE(m.relmse_without_reference_noise.has_value());
    EXPECT_GT(m.relmse, 1.7 * own_error);
    EXPECT_NEAR(*m.relmse_without_reference_noise, own_error, 0.1 * own_error);

    // Without variance channels there is nothing to take out.
    const Image plain = testing::render_synthetic(noisy, 16, 2);
    Image colour_only(plain.width(), plain.height(), {"R", "G", "B"});
    for (int y = 0; y < plain.height(); ++y)
        for (int x = 0; x < plain.width(); ++x) colour_only.set_color(x, y, plain.color(x, y));
    EXPECT_FALSE(compute_metrics(ImagePair(test, colour_only)).relmse_without_reference_noise.has_value());
}

TEST(ImagePair, SizeMismatchIsItsOwnError) {
    const Image a = constant_image(4, 4, 1.0f), b = constant_image(4, 5, 1.0f);
    EXPECT_THROW(ImagePair(a, b), SizeMismatch);
    EXPECT_THROW(ImagePair(a, Image(4, 4, {"Y"})), InputError);
}

TEST(ZTest, NanFailsTheImage) {
    Image test = render_synthetic({16, 1.0f, 1.0f}, 16, 1);
    const Image reference = render_synthetic({16, 1.0f, 1.0f}, 64, 2);
    ASSERT_TRUE(z_test(ImagePair(test, reference)).passed);
    test.at(3, 4, 1) = std::nanf("");
    const ZTestResult r = z_test(ImagePair(test, reference));
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.nonfinite, 1u);
    EXPECT_NE(r.reason.find("NaN"), std::string::npos);
}

// The main guard against false alarms: a correct but noisy render.
TEST(ZTest, UnbiasedLowSppRenderPasses) {
    const SyntheticScene scene{64, 1.0f, 1.0f};
    const Image reference = render_synthetic(scene, 256, 1);
    for (uint64_t seed : {2, 3, 4}) {
        const ZTestResult r = z_test(ImagePair(render_synthetic(scene, 16, seed), reference));
        EXPECT_TRUE(r.passed) << "seed " << seed << ": " << r.reason;
        EXPECT_GT(r.pass_fraction, 0.999);
    }
}

// A per-pixel test detects biases above the per-pixel noise: with 0.2 %
// noise in each pixel mean, a 2 % bias is ten standard deviations.
TEST(ZTest, ConstantTwoPercentBiasFails) {
    const SyntheticScene unbiased{64, 0.1f, 1.0f}, biased{64, 0.1f, 1.02f};
    const Image reference = render_synthetic(unbiased, 1024, 1);
    EXPECT_TRUE(z_test(ImagePair(render_synthetic(unbiased, 256, 2), reference)).passed);
    const ZTestResult r = z_test(ImagePair(render_synthetic(biased, 256, 2), reference));
    EXPECT_FALSE(r.passed);
    EXPECT_LT(r.pass_fraction, 0.5);
}

TEST(ZTest, PerturbedBlockFailsAndErrorMapsLocateIt) {
    const SyntheticScene scene{64, 0.1f, 1.0f};
    const Image test = render_synthetic(scene, 256, 2);
    Image reference = render_synthetic(scene, 1024, 1);
    const int x0 = 32, y0 = 16, block = 16;
    const auto inside = [&](int x, int y) { return x >= x0 && x < x0 + block && y >= y0 && y < y0 + block; };
    for (int y = y0; y < y0 + block; ++y)
        for (int x = x0; x < x0 + block; ++x) reference.set_color(x, y, 1.05f * reference.color(x, y));

    const ImagePair images(test, reference);
    const Comparison c = compare(images);
    EXPECT_FALSE(c.z_test.passed);
    EXPECT_TRUE(inside(c.metrics.max_error_x, c.metrics.max_error_y));

    const Image rejected = rejection_map(c.z_test);
    int rejected_inside = 0, rejected_outside = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (rejected.at(x, y, 0) >= 1.0f) ++(inside(x, y) ? rejected_inside : rejected_outside);
    EXPECT_GT(rejected_inside, 0.95 * block * block);
    EXPECT_EQ(rejected_outside, 0);

    // Every error map is largest in the block.
    for (ErrorMetric metric : {ErrorMetric::AE, ErrorMetric::SE, ErrorMetric::RAE, ErrorMetric::RSE}) {
        const Image map = error_map(images, metric);
        double inside_mean = 0, outside_mean = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) (inside(x, y) ? inside_mean : outside_mean) += map.at(x, y, 0);
        inside_mean /= block * block;
        outside_mean /= 64 * 64 - block * block;
        EXPECT_GT(inside_mean, 10 * outside_mean) << metric_name(metric);
    }
    // E is signed: the test is darker than the brightened reference.
    EXPECT_LT(error_map(images, ErrorMetric::E).at(x0 + 5, y0 + 5, 0), 0.0f);
}

TEST(ZTest, NoiseFreePixelsCompareToRoundOff) {
    const Image a = constant_image(8, 8, 0.5f);
    Image b = a;
    b.at(2, 2, 0) = 0.5f * (1 + 1e-6f);
    EXPECT_TRUE(z_test(ImagePair(a, b)).passed);
    b.at(2, 2, 0) = 0.5f * 1.01f;
    EXPECT_EQ(z_test(ImagePair(a, b)).rejected, 1u);
}

}  // namespace
}  // namespace wb::compare
