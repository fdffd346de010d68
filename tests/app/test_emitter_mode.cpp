// The emitter mode of the workbench: the explorer draws the directions an
// emitter samples from the reference point, the histogram shows the engine's
// chi2 test of them (green for a correct light, red for a zoo entry); the
// sweep's size x distance grid is in test_sweep_view.cpp.
#include "gui_runner.h"

#include <gtest/gtest.h>

namespace wb::test {
namespace {

bool emitter_verdict(const Screenshot& s) { return s.regions.value("histogram.banner.good", false); }

TEST(GuiEmitterMode, ExplorerShowsTheSampledDirections) {
    const Screenshot few = take_screenshot("emitter_few", "--view explorer --emitter rectangle --param distance=1.5 "
                                                          "--theta 30 --samples 32");
    const Screenshot many = take_screenshot("emitter_many", "--view explorer --emitter rectangle --param distance=1.5 "
                                                            "--theta 30 --samples 262144");
    ASSERT_EQ(few.exit_code, 0) << few.output;
    ASSERT_EQ(many.exit_code, 0) << many.output;
    const Rect canvas = many.region("explorer.canvas");
    ASSERT_GT(canvas.width, 50) << many.regions.dump();
    // The light's outline and the guides are drawn in both; the samples make
    // the difference.
    EXPECT_GT(many.variance(canvas), 1.5 * few.variance(few.region("explorer.canvas")));
}

TEST(GuiEmitterMode, HistogramOfACorrectSphereLightIsGreenAndOfTheAreaMeasureBugRed) {
    const Screenshot good = take_screenshot("emitter_histogram", "--view histogram --emitter sphere --param distance=2 "
                                                                 "--theta 50 --samples 262144 --seed 3");
    ASSERT_EQ(good.exit_code, 0) << good.output;
    EXPECT_TRUE(emitter_verdict(good)) << good.output;
    const Rect observed = good.region("histogram.observed"), expected = good.region("histogram.expected");
    ASSERT_GT(observed.width, 100) << good.regions.dump();
    EXPECT_LT(good.mean_abs_difference(observed, expected), 6.0);
    EXPECT_GT(good.variance(observed), 100.0);

    // Grazing: binned in the plane of the light.
    const Screenshot bad = take_screenshot("emitter_histogram_zoo", "--view histogram --emitter zoo/area_pdf_area_measure "
                                                                    "--param distance=2 --theta 88.5 --samples 65536 --seed 3");
    ASSERT_EQ(bad.exit_code, 0) << bad.output;
    EXPECT_FALSE(emitter_verdict(bad));
    EXPECT_TRUE(bad.regions.contains("histogram.banner")) << bad.regions.dump();
}

TEST(GuiEmitterMode, AnEmitterAndABSDFAtOnceIsABadOption) {
    const Screenshot s = take_screenshot("emitter_bad", "--view explorer --emitter sphere --bsdf diffuse");
    EXPECT_EQ(s.exit_code, 2) << s.output;
}

}  // namespace
}  // namespace wb::test
