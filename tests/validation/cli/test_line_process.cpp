#include "validation/cli/line_process.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace wb::cli;

namespace {

std::filesystem::path stderr_file(const char* name) { return std::filesystem::temp_directory_path() / name; }

}  // namespace

TEST(LineProcess, AnswersEachLineInTurn) {
    LineProcess echo("while read line; do echo \"got $line\"; done", stderr_file("wb_line_process_echo.txt"));
    for (const char* word : {"roughconductor ggx", "two", ""}) {
        ASSERT_TRUE(echo.write_line(word));
        EXPECT_EQ(echo.read_line(), "got " + std::string(word));
    }
    EXPECT_EQ(echo.finish(), 0);
}

TEST(LineProcess, AProgramThatExitsEndsItsOutputAndGivesItsCode) {
    LineProcess gone("echo ready; exit 3", stderr_file("wb_line_process_exit.txt"));
    EXPECT_EQ(gone.read_line(), "ready");
    EXPECT_EQ(gone.read_line(), std::nullopt);
    EXPECT_EQ(gone.finish(), 3);
}

TEST(LineProcess, WritingToAProgramThatHasExitedFailsWithoutKillingTheCaller) {
    LineProcess gone("exit 0", stderr_file("wb_line_process_gone.txt"));
    EXPECT_EQ(gone.read_line(), std::nullopt);  // its output ended: it has exited
    bool written = true;
    for (int i = 0; i < 100 && written; ++i) written = gone.write_line(std::string(4096, 'x'));
    EXPECT_FALSE(written);
    EXPECT_EQ(gone.finish(), 0);
}
