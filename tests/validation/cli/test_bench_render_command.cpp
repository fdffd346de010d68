// `warpbench bench render` plumbing: the rows, the skipped Mitsuba rows and
// the memory line are printed and the exit code is right. Timing targets
// are never checked here: they belong to the benchmark's output.
#include "tests/validation/regress/cli_process.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <iterator>
#include <sstream>

namespace wb {
namespace {

namespace fs = std::filesystem;
using testing::contains;

using CliResult = testing::SplitProcessResult;

// Runs `warpbench bench render <args>` on the shipped scenes with a tiny budget.
CliResult bench_render(const std::vector<std::string>& args) {
    const fs::path dir = testing::fresh_directory("bench-render");
    std::string command = fmt::format(
        "'{0}' bench render --seconds 0.2 --threads 2 --scenes-dir '{1}/scenes' --mitsuba-script '{1}/scripts/mitsuba-bench'",
        WARPBENCH_CLI, WARPBENCH_SOURCE_DIR);
    for (const auto& a : args) command += fmt::format(" '{}'", a);
    CliResult result = testing::run_process_split(command, dir);
    fs::remove_all(dir);
    return result;
}


// The whitespace-separated fields of the first line that starts with `start`.
std::vector<std::string> row_fields(const std::string& text, const std::string& start) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(start, 0) == 0) {
            std::istringstream words(line);
            return {std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
        }
    return {};
}

int count(const std::string& text, const std::string& part) {
    int n = 0;
    for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

TEST(BenchRenderCommand, PrintsOurRowsTheCeilingAndMemoryWithoutMitsuba) {
    const CliResult r = bench_render({"--no-mitsuba"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "Mitsuba rows skipped: --no-mitsuba")) << r.out;
    EXPECT_TRUE(contains(r.out, "cbox   warpbench path")) << r.out;
    EXPECT_TRUE(contains(r.out, "veach  warpbench path")) << r.out;
    // The shipped references carry variance: our rows get an own relMSE.
    EXPECT_TRUE(contains(r.out, "relMSE  own relMSE")) << r.out;
    for (const std::string scene : {"cbox", "veach"}) {
        const std::vector<std::string> row = row_fields(r.out, scene + " ");
        ASSERT_GE(row.size(), 3u) << r.out;
        EXPECT_EQ(row.back(), "-") << "no JIT seconds for us: " << r.out;
        EXPECT_NO_THROW((void)std::stod(row[row.size() - 2])) << "own relMSE of " << scene << ": " << r.out;
    }
    EXPECT_EQ(count(r.out, "ceiling: Embree rtcIntersect1"), 2) << r.out;
    EXPECT_EQ(count(r.out, "of it (target >= 70%"), 2) << r.out;
    EXPECT_EQ(count(r.out, "traced alone: "), 2) << r.out;
    EXPECT_EQ(count(r.out, "% of our render time"), 2) << r.out;
    EXPECT_EQ(count(r.out, "with shading free: at most "), 2) << r.out;
    EXPECT_FALSE(contains(r.out, "3x scalar_rgb =")) << "needs the scalar_rgb row: " << r.out;
    EXPECT_TRUE(contains(r.out, "peak RSS: ")) << r.out;
    EXPECT_TRUE(contains(r.out, "image buffers + 64 MiB")) << r.out;
    EXPECT_FALSE(contains(r.out, "llvm_ad_rgb")) << r.out;
    EXPECT_FALSE(contains(r.out, "Mitsuba's processes")) << r.out;
}

TEST(BenchRenderCommand, MitsubaMissingSkipsOnlyItsRows) {
    const CliResult r = bench_render({"--scenes", "cbox", "--python", "/nonexistent/python3"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "cbox   warpbench path")) << r.out;
    EXPECT_TRUE(contains(r.out, "mitsuba llvm_ad_rgb")) << r.out;
    EXPECT_TRUE(contains(r.out, "mitsuba scalar_rgb")) << r.out;
    EXPECT_EQ(count(r.out, "skipped: /nonexistent/python3 not found"), 2) << r.out;
    EXPECT_FALSE(contains(r.out, "relMSE llvm_ad_rgb / ours")) << r.out;
    EXPECT_EQ(count(r.out, "ceiling: Embree rtcIntersect1"), 1) << r.out;
    EXPECT_FALSE(contains(r.out, "veach")) << r.out;
}

TEST(BenchRenderCommand, UnknownSceneIsBadInput) {
    const CliResult r = bench_render({"--scenes", "nosuchscene", "--no-mitsuba"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(contains(r.err, "no scene named 'nosuchscene'")) << r.err;
}

TEST(BenchCommand, ChiSquareAndRenderAreSubcommands) {
    const testing::ProcessResult help = testing::run_warpbench("bench --help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_TRUE(contains(help.output, "chi2")) << help.output;
    EXPECT_TRUE(contains(help.output, "render")) << help.output;
}

}  // namespace
}  // namespace wb
