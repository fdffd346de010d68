// The render view loads a scene, renders it on a worker thread and shows it.
#include "gui_runner.h"

#include <gtest/gtest.h>

namespace wb::test {
namespace {

TEST(GuiRenderView, RendersTheCornellBox) {
    const Screenshot s = take_screenshot(
        "render_cbox", std::string("--view render --scene '") + WARPBENCH_SOURCE_DIR + "/scenes/cbox/cbox_mitsuba.xml'");
    ASSERT_EQ(s.exit_code, 0) << s.output;
    const Rect r = s.region("render.image");
    ASSERT_GT(r.width, 100) << s.regions.dump();
    EXPECT_GT(s.variance(r), 500.0);
}

TEST(GuiRenderView, ABadSceneIsReportedInTheView) {
    const Screenshot s = take_screenshot("render_missing", "--view render --scene /nonexistent/scene.xml");
    EXPECT_EQ(s.exit_code, 0) << s.output;
    EXPECT_TRUE(s.region("render.image").width == 0);
}

}  // namespace
}  // namespace wb::test
