// Ctrl-C during `warpbench regress`: the finished cases are published, the
// case in flight is dropped without writing anything, references are left
// as they were, and the exit code is 130.
#include "cli_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace wb::testing {
namespace {

namespace fs = std::filesystem;


nlohmann::json cross_case(const std::string& name, const nlohmann::json& budget) {
    nlohmann::json c{{"name", name}, {"scene", SpheresScene}, {"integrator", "normals"}, {"against", {{"integrator", "normals"}, {"spp", 4}}}};
    c.update(budget);
    return c;
}

fs::path write_cases(const fs::path& dir, const nlohmann::json& cases) {
    std::ofstream(dir / "suite.json") << nlohmann::json{{"defaults", {{"defines", {{"res", "16"}}}}}, {"cases", cases}}.dump(2);
    return dir / "suite.json";
}

bool has_temporary_files(const fs::path& dir) {
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        if (entry.path().string().find(".tmp") != std::string::npos) return true;
    return false;
}

TEST(RegressInterrupt, PublishesFinishedCasesAndExits130) {
    const fs::path dir = fresh_directory("regress-interrupt");
    // A quick case, then one that only Ctrl-C ends in time.
    write_cases(dir, {cross_case("quick", {{"spp", 4}}), cross_case("endless", {{"seconds", 600}}), cross_case("never", {{"spp", 4}})});
    const pid_t pid = spawn_warpbench(dir, {"regress", "--suite", "suite.json", "--json", "out/results.json"}, dir / "log.txt");
    ASSERT_GE(pid, 0);
    // The quick case's verdict line is printed once it is finished.
    const bool quick_done = wait_until([&] { return read_text(dir / "log.txt").find(" quick ") != std::string::npos; }, 60);
    const int exit_code = interrupt_and_wait(pid, 30);
    ASSERT_TRUE(quick_done) << read_text(dir / "log.txt");
    EXPECT_EQ(exit_code, 130) << read_text(dir / "log.txt");
    EXPECT_NE(read_text(dir / "log.txt").find("interrupted: 1 of 3 cases finished"), std::string::npos) << read_text(dir / "log.txt");

    const nlohmann::json results = nlohmann::json::parse(read_text(dir / "out/results.json"));
    ASSERT_EQ(results.at("cases").size(), 1u);
    EXPECT_EQ(results["cases"][0].at("name"), "quick");
    EXPECT_FALSE(fs::exists(dir / "out/results.renders/endless.exr"));
    EXPECT_FALSE(has_temporary_files(dir));
}

TEST(RegressInterrupt, LeavesTheReferenceBeingUpdatedUntouched) {
    const fs::path dir = fresh_directory("regress-interrupt-update");
    fs::create_directories(dir / "refs");
    std::ofstream(dir / "refs/a.exr") << "the old reference";
    std::ofstream(dir / "refs/a.json") << "{\"old\": true}";
    // The reference render is far longer than the test waits.
    write_cases(dir, {{{"name", "a"}, {"scene", SpheresScene}, {"integrator", "normals"}, {"spp", 4},
                       {"reference", "refs/a.exr"}, {"reference_spp", 100000000}}});
    const pid_t pid = spawn_warpbench(dir, {"regress", "--update-references", "--suite", "suite.json", "--json", "r.json"},
                                      dir / "log.txt");
    ASSERT_GE(pid, 0);
    const bool rendering = wait_until([&] { return read_text(dir / "log.txt").find("update reference") != std::string::npos; }, 60);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const int exit_code = interrupt_and_wait(pid, 30);
    ASSERT_TRUE(rendering) << read_text(dir / "log.txt");
    EXPECT_EQ(exit_code, 130) << read_text(dir / "log.txt");
    EXPECT_EQ(read_text(dir / "refs/a.exr"), "the old reference");
    EXPECT_EQ(read_text(dir / "refs/a.json"), "{\"old\": true}");
    EXPECT_EQ(nlohmann::json::parse(read_text(dir / "r.json")).at("cases").size(), 0u);
    EXPECT_FALSE(has_temporary_files(dir));
}

}  // namespace
}  // namespace wb::testing
