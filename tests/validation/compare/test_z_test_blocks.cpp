// The block form of the z-test (ZTestOptions::block_size): heavy-tailed
// pixels that defeat the per-pixel test are judged correctly from block
// means, and a +5 % 16x16 defect is still caught.
#include "validation/compare/z_test.h"

#include "synthetic_render.h"

#include <gtest/gtest.h>

namespace wb::compare {
namespace {

// Every sample is 0 except, with probability 1/64, the value 64 (mean 1):
// the radiance of a pixel lit only by rare paths, e.g. a small light found
// by BSDF sampling. At 16 spp most pixels see no hit and report 0 +- 0.
Image render_rare_events(uint32_t spp, uint64_t seed) {
    SceneNode box;
    box.type = "box";
    const auto filter = create_filter(box);
    RenderTask task{{32, 32}, filter.get(), [](const Point2f&, Sampler& sampler) -> Color3f {
                        return Color3f::Constant(sampler.next_1d() < 1.0f / 64.0f ? 64.0f : 0.0f);
                    }};
    RenderOptions options;
    options.spp = spp;
    options.seed = seed;
    return render(task, options).image;
}

// The reference of the rare-event renders: mean 1 everywhere, from a
// low-variance estimator (0.5 per-sample noise at 256 spp), the way path_mis
// renders what path_mats finds rarely.
Image low_variance_reference() {
    testing::SyntheticScene flat;
    flat.size = 32;
    flat.noise = 0.5f;
    Image reference = testing::render_synthetic(flat, 256, 2);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            reference.set_color(x, y, reference.color(x, y) / testing::smooth_pattern({x + 0.5f, y + 0.5f}, 32));
    return reference;
}

TEST(ZTestBlocks, RarePixelsFailPerPixelButPassAsBlocks) {
    // The reference comes from a low-variance estimator of the same mean (the
    // way path_mis renders what path_mats finds rarely), so its per-sample
    // variance cannot stand in for the test's.
    const ImagePair images(render_rare_events(16, 1), low_variance_reference());
    const ZTestResult per_pixel = z_test(images);
    EXPECT_FALSE(per_pixel.passed) << "zero-hit pixels (0 +- 0 against 1 +- 0.25) should defeat the per-pixel test";
    ZTestOptions blocks;
    blocks.block_size = 8;  // 1024 test samples per block
    const ZTestResult r = z_test(images, blocks);
    EXPECT_TRUE(r.passed) << r.reason;
    EXPECT_EQ(r.pixel_channels, 3u * 4u * 4u);
    EXPECT_EQ(r.p_values.width(), 32);  // maps stay at the image's resolution
}

TEST(ZTestNeighbourhood, PixelsThatMissedTheRareHitsBorrowTheirNeighboursSpread) {
    // At 36 spp a quarter of the pixels see no hit: 0 +- 0 on their own, and
    // 0 +- sqrt(0.1 / 36) with the reference's per-sample variance. The
    // test's own neighbours show the spread that the missing hits would have
    // had, so the pixel mean is judged against it.
    const ImagePair images(render_rare_events(36, 3), low_variance_reference());
    ZTestOptions own_pixel_only;
    own_pixel_only.neighbourhood_radius = 0;
    const ZTestResult alone = z_test(images, own_pixel_only);
    EXPECT_FALSE(alone.passed);
    EXPECT_LT(alone.pass_fraction, 0.9);
    const ZTestResult pooled = z_test(images);
    EXPECT_TRUE(pooled.passed) << pooled.reason;
    // Biased by a factor 2, the same estimator is still rejected.
    Image doubled = images.test;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) doubled.set_color(x, y, 2.0f * doubled.color(x, y));
    EXPECT_FALSE(z_test(ImagePair(doubled, images.reference)).passed);
}

TEST(ZTestBlocks, StillCatchAFivePercentBlock) {
    testing::SyntheticScene scene;  // 64 x 64, smooth, per-sample noise
    Image reference = testing::render_synthetic(scene, 2048, 2);
    for (int y = 24; y < 40; ++y)
        for (int x = 8; x < 24; ++x) reference.set_color(x, y, 1.05f * reference.color(x, y));
    ZTestOptions blocks;
    blocks.block_size = 4;
    const ZTestResult r = z_test(ImagePair(testing::render_synthetic(scene, 512, 1), reference), blocks);
    EXPECT_FALSE(r.passed);
    // The defect's blocks are the rejected ones.
    EXPECT_LT(r.p_values.at(15, 31, 0), r.significance) << "z " << r.z.at(15, 31, 0) << " block z at (50,50) " << r.z.at(50, 50, 0);
    EXPECT_GT(r.p_values.at(50, 50, 0), r.significance);
}

TEST(ZTestBlocks, UnbiasedSmoothRenderPasses) {
    testing::SyntheticScene scene;
    ZTestOptions blocks;
    blocks.block_size = 4;
    const ZTestResult r =
        z_test(ImagePair(testing::render_synthetic(scene, 64, 1), testing::render_synthetic(scene, 256, 2)), blocks);
    EXPECT_TRUE(r.passed) << r.reason;
}

}  // namespace
}  // namespace wb::compare
