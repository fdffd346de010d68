// The sweep view fills its grid from the engine's chi2 and consistency
// checks, cell by cell, and shows it: alpha x IOR for a BSDF, size x
// distance for an emitter.
#include "gui_runner.h"

#include <gtest/gtest.h>

namespace wb::test {
namespace {

void expect_filled_grid(const std::string& name, const std::string& arguments) {
    const Screenshot s = take_screenshot(name, arguments);
    ASSERT_EQ(s.exit_code, 0) << s.output;
    const Rect grid = s.region("sweep.grid");
    ASSERT_GT(grid.width, 200) << s.regions.dump();
    // Filled cells are coloured (green to red); unfilled ones are grey.
    const auto c = s.mean_color(grid);
    EXPECT_GT(std::max({c[0], c[1]}), c[2] + 40) << "cells look unfilled";
    EXPECT_GT(s.variance(grid), 200.0);
}

TEST(GuiSweepView, FillsTheGridForARoughConductor) {
    expect_filled_grid("sweep", "--view sweep --bsdf roughconductor --theta 30 --samples 4096");
}

TEST(GuiSweepView, FillsTheSizeByDistanceGridForASphereLight) {
    expect_filled_grid("emitter_sweep", "--view sweep --emitter sphere --theta 40 --samples 4096");
}

}  // namespace
}  // namespace wb::test
