// The compare view shows two images and their error map.
#include "gui_runner.h"

#include "renderer/core/pcg32.h"
#include "renderer/image/exr.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

namespace wb::test {
namespace {

namespace fs = std::filesystem;

// A smooth reference image and a noisy copy of it (the "render").
std::pair<std::string, std::string> write_image_pair() {
    const fs::path dir = fs::temp_directory_path() / fmt::format("warpbench-gui-compare-{}", ::getpid());
    fs::create_directories(dir);
    const int w = 160, h = 120;
    Image reference(w, h, RgbChannels), noisy(w, h, RgbChannels);
    PCG32 rng;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float r = std::hypot(x - 80.0f, y - 60.0f) < 35 ? 0.9f : 0.1f + 0.5f * x / w;
            const Color3f c(r, 0.3f + 0.4f * y / h, 0.5f);
            reference.set_color(x, y, c);
            noisy.set_color(x, y, c * (0.6f + 0.8f * rng.next_float()));
        }
    const std::string a = (dir / "reference.exr").string(), b = (dir / "render.exr").string();
    write_exr(a, reference);
    write_exr(b, noisy);
    return {a, b};
}

TEST(GuiCompareView, ShowsBothImagesSideBySide) {
    const auto [a, b] = write_image_pair();
    const Screenshot s = take_screenshot("compare_side", fmt::format("--view compare --images '{}' '{}'", a, b));
    ASSERT_EQ(s.exit_code, 0) << s.output;
    for (const char* region : {"compare.a", "compare.b"}) {
        const Rect r = s.region(region);
        ASSERT_GT(r.width, 50) << region;
        EXPECT_GT(s.variance(r), 100.0) << region;
    }
}

TEST(GuiCompareView, ErrorMapIsDarkForIdenticalImagesAndBrightForDifferentOnes) {
    const auto [a, b] = write_image_pair();
    const Screenshot same = take_screenshot("compare_same", fmt::format("--view compare --compare error --images '{}' '{}'", a, a));
    const Screenshot diff = take_screenshot("compare_diff", fmt::format("--view compare --compare error --images '{}' '{}'", a, b));
    ASSERT_EQ(same.exit_code, 0) << same.output;
    ASSERT_EQ(diff.exit_code, 0) << diff.output;
    const auto dark = same.mean_color(same.region("compare.image"));
    const auto bright = diff.mean_color(diff.region("compare.image"));
    // Zero error maps to the bottom of magma (near black); noise does not.
    EXPECT_LT(dark[0] + dark[1] + dark[2], 30.0);
    EXPECT_GT(bright[0] + bright[1] + bright[2], 120.0);
    EXPECT_GT(diff.variance(diff.region("compare.image")), 200.0);
}

TEST(GuiCompareView, SplitAndFlickerModesDraw) {
    const auto [a, b] = write_image_pair();
    for (const char* mode : {"split", "flicker"}) {
        const Screenshot s =
            take_screenshot(std::string("compare_") + mode, fmt::format("--view compare --compare {} --images '{}' '{}'", mode, a, b));
        ASSERT_EQ(s.exit_code, 0) << s.output;
        EXPECT_GT(s.variance(s.region("compare.image")), 100.0) << mode;
    }
}

TEST(GuiCompareView, AMissingImageIsReportedNotFatal) {
    const Screenshot s = take_screenshot("compare_missing", "--view compare --images /nonexistent/a.exr /nonexistent/b.exr");
    EXPECT_EQ(s.exit_code, 0) << s.output;
    EXPECT_TRUE(s.loaded());
}

}  // namespace
}  // namespace wb::test
