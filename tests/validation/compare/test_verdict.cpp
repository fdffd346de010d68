#include "validation/compare/verdict.h"

#include "synthetic_render.h"

#include <gtest/gtest.h>

namespace wb::compare {
namespace {

Image constant(float value) {
    Image image(4, 4, RgbChannels);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) image.set_color(x, y, Color3f::Constant(value));
    return image;
}

TEST(Verdict, DefaultMetricIsZWithVarianceElseRelmse) {
    const ImagePair plain(constant(1), constant(1));
    EXPECT_EQ(deciding_metric(plain, {}), "relmse");
    const Image noisy = wb::testing::render_synthetic({}, 4, 1);
    EXPECT_EQ(deciding_metric(ImagePair(noisy, noisy), {}), "z");
    EXPECT_EQ(deciding_metric(plain, {"mae"}), "mae");
    EXPECT_THROW(deciding_metric(plain, {"psnr"}), InputError);
}

TEST(Verdict, ThresholdsOfRelmse) {
    // relMSE of 1.01 against 1 is (0.01 / 1.01)^2 = 9.8e-5 per pixel-channel.
    const Comparison c = compare(ImagePair(constant(1.01f), constant(1)));
    EXPECT_NEAR(c.metrics.relmse, 9.8e-5, 1e-6);
    EXPECT_EQ(judge(c, "relmse", {}), Verdict::Pass);
    EXPECT_EQ(judge(c, "relmse", {"", 1e-5, {}}), Verdict::Failure);
    EXPECT_EQ(judge(c, "relmse", {"", {}, 1e-5}), Verdict::Warning);
    EXPECT_STREQ(to_string(Verdict::Warning), "WARNING");
}

TEST(Verdict, NonFinitePixelsFail) {
    Image test = constant(1);
    test.set_color(1, 2, Color3f(NAN, 1, 1));
    const Comparison c = compare(ImagePair(test, constant(1)));
    EXPECT_EQ(judge(c, "mse", {"", 1e9, {}}), Verdict::Failure);
}

TEST(Verdict, ZTestFailsABiasedRender) {
    // Per-sample noise 0.2 / sqrt(12) over 64 spp: a pixel mean is known to
    // 0.7 %, so a 20 % bias is rejected everywhere, no bias nowhere.
    const Image reference = wb::testing::render_synthetic({64, 0.2f, 1.0f}, 64, 1);
    const Image same = wb::testing::render_synthetic({64, 0.2f, 1.0f}, 64, 2);
    const Image biased = wb::testing::render_synthetic({64, 0.2f, 1.2f}, 64, 3);
    EXPECT_NE(judge(compare(ImagePair(same, reference)), "z", {}), Verdict::Failure);
    EXPECT_EQ(judge(compare(ImagePair(biased, reference)), "z", {}), Verdict::Failure);
}

}  // namespace
}  // namespace wb::compare
