// The sweep view fills its alpha x IOR grid from the engine's chi2 and
// consistency checks, cell by cell, and shows it.
#include "gui_runner.h"

#include <gtest/gtest.h>

namespace wb::test {
namespace {

TEST(GuiSweepView, FillsTheGridForARoughConductor) {
    const Screenshot s = take_screenshot("sweep", "--view sweep --bsdf roughconductor --theta 30 --samples 4096");
    ASSERT_EQ(s.exit_code, 0) << s.output;
    const Rect grid = s.region("sweep.grid");
    ASSERT_GT(grid.width, 200) << s.regions.dump();
    // Filled cells are coloured (green to red); unfilled ones are grey.
    const auto c = s.mean_color(grid);
    EXPECT_GT(std::max({c[0], c[1]}), c[2] + 40) << "cells look unfilled";
    EXPECT_GT(s.variance(grid), 200.0);
}

}  // namespace
}  // namespace wb::test
