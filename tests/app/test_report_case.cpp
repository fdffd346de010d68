// The compare view opens a case of a regression report directly: the
// results JSON `warpbench regress --json` writes, or the folder holding it.
#include "gui_runner.h"

#include "renderer/image/exr.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace wb::test {
namespace {

namespace fs = std::filesystem;

// Runs the shipped suite's cbox-normals case into a fresh folder.
fs::path regress_results() {
    const fs::path dir = fs::temp_directory_path() / fmt::format("warpbench-gui-report-{}", ::getpid());
    fs::remove_all(dir);
    fs::create_directories(dir);
    const CommandResult r = run_command(fmt::format("cd '{}' && '{}' regress --suite scenes/suite.json --only '^cbox-normals$' "
                                                    "--json '{}/results.json'",
                                                    WARPBENCH_SOURCE_DIR, WARPBENCH_CLI, dir.string()));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir;
}

bool banner_is_green(const Screenshot& s) {
    Rect banner = s.region("compare.banner");
    banner.x += 2;
    banner.width = 8;
    const auto c = s.mean_color(banner);
    return c[1] > c[0] + 40 && c[1] > c[2] + 40;
}

bool banner_is_red(const Screenshot& s) {
    Rect banner = s.region("compare.banner");
    banner.x += 2;
    banner.width = 8;
    const auto c = s.mean_color(banner);
    return c[0] > c[1] + 60 && c[0] > c[2] + 60;
}

TEST(GuiReportCase, OpensAPassingCaseFromTheResultsFolder) {
    const fs::path dir = regress_results();
    const Screenshot s = take_screenshot("report_pass", fmt::format("--view compare --report-case '{}' cbox-normals", dir.string()));
    ASSERT_EQ(s.exit_code, 0) << s.output;
    for (const char* region : {"compare.a", "compare.b"}) {
        ASSERT_GT(s.region(region).width, 50) << region << " " << s.regions.dump();
        EXPECT_GT(s.variance(s.region(region)), 100.0) << region;
    }
    EXPECT_TRUE(s.regions.value("compare.banner.good", false));
    EXPECT_TRUE(banner_is_green(s));
}

// The same case with its render darkened: regress::judge fails it again in
// the GUI, the banner turns red and the view opens on the error map.
TEST(GuiReportCase, ABiasedRenderFailsAndOpensOnTheErrorMap) {
    const fs::path dir = regress_results();
    nlohmann::json results = nlohmann::json::parse(std::ifstream(dir / "results.json"));
    nlohmann::json& c = results.at("cases").at(0);
    const fs::path render = dir / c.at("test_image").get<std::string>();
    ExrFile exr = read_exr(render.string());
    for (int y = 0; y < exr.image.height(); ++y)
        for (int x = 0; x < exr.image.width(); ++x) exr.image.set_color(x, y, exr.image.color(x, y) * 0.8f);
    write_exr((dir / "darker.exr").string(), exr.image);
    c["test_image"] = "darker.exr";
    std::ofstream(dir / "biased.json") << results.dump(2);

    const Screenshot s = take_screenshot("report_fail", fmt::format("--view compare --report-case '{}' cbox-normals",
                                                                     (dir / "biased.json").string()));
    ASSERT_EQ(s.exit_code, 0) << s.output;
    EXPECT_FALSE(s.regions.value("compare.banner.good", true));
    EXPECT_TRUE(banner_is_red(s));
    EXPECT_GT(s.region("compare.image").width, 50) << s.regions.dump();
    EXPECT_GT(s.region("compare.colorbar").height, 50);
}

TEST(GuiReportCase, AnUnknownCaseIsReportedNotFatal) {
    const fs::path dir = regress_results();
    const Screenshot s = take_screenshot("report_unknown", fmt::format("--view compare --report-case '{}' no-such-case", dir.string()));
    EXPECT_EQ(s.exit_code, 0) << s.output;
    EXPECT_TRUE(s.loaded());
    EXPECT_EQ(s.region("compare.a").width, 0);
}

}  // namespace
}  // namespace wb::test
