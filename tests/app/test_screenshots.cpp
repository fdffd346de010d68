// Every view renders under Xvfb: the PNG is written with the requested size
// and is not blank.
#include "gui_runner.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace wb::test {
namespace {

// Pixel variance of a screenshot that shows real content; a blank window
// (uniform background plus the tab bar) stays far below it.
constexpr double ContentVarianceFloor = 150.0;

void expect_view_renders(const std::string& name, const std::string& args, const std::string& region) {
    const Screenshot s = take_screenshot(name, args);
    ASSERT_EQ(s.exit_code, 0) << s.output;
    ASSERT_TRUE(s.loaded()) << s.output;
    const Rect r = s.region(region);
    ASSERT_GT(r.width, 50) << "view did not report its region " << region << "\n" << s.regions.dump();
    EXPECT_GT(s.variance(r), ContentVarianceFloor) << region << " looks blank";
}

TEST(GuiScreenshot, WritesThePngWithTheRequestedSize) {
    const Screenshot s = take_screenshot("size", "--view explorer --warp square --samples 1024 --size 900x600");
    ASSERT_EQ(s.exit_code, 0) << s.output;
    ASSERT_TRUE(s.loaded());
    EXPECT_EQ(s.width, 900);
    EXPECT_EQ(s.height, 600);
    EXPECT_GT(s.variance(), ContentVarianceFloor);
}

TEST(GuiScreenshot, ExplorerShowsWarpSamples) {
    expect_view_renders("explorer_warp", "--view explorer --warp cosine_hemisphere --samples 65536", "explorer.canvas");
}

TEST(GuiScreenshot, ExplorerShowsBSDFSamples) {
    expect_view_renders("explorer_bsdf", "--view explorer --bsdf diffuse --theta 30", "explorer.canvas");
}

TEST(GuiScreenshot, ExplorerCanvasIsEmptyWithoutSamplesButNotWithThem) {
    // The same view with 32 points vs 65536: the canvas variance grows with
    // the drawn points, so the variance check measures the samples.
    const Screenshot few = take_screenshot("explorer_few", "--view explorer --warp square --samples 32");
    const Screenshot many = take_screenshot("explorer_many", "--view explorer --warp square --samples 65536");
    ASSERT_EQ(few.exit_code, 0) << few.output;
    ASSERT_EQ(many.exit_code, 0) << many.output;
    EXPECT_GT(many.variance(many.region("explorer.canvas")), 2 * few.variance(few.region("explorer.canvas")));
}

TEST(GuiScreenshot, WithoutADisplayExitsTwoAndSuggestsXvfb) {
    const CommandResult r =
        run_command(std::string("env -u DISPLAY -u WAYLAND_DISPLAY '") + WARPBENCH_GUI + "' --screenshot unused.png");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("xvfb-run -a"), std::string::npos) << r.output;
}

TEST(GuiScreenshot, BadOptionsExitTwo) {
    const Screenshot s = take_screenshot("bad", "--size 10xbanana");
    EXPECT_EQ(s.exit_code, 2) << s.output;
    EXPECT_NE(s.output.find("--size"), std::string::npos) << s.output;
}

}  // namespace
}  // namespace wb::test
