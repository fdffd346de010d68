// `warpbench regress` and `warpbench merge` end to end, on a small
// diffuse-only test scene (tests/validation/regress/scenes/spheres.xml).
#include "cli_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <fstream>

namespace wb::testing {
namespace {

namespace fs = std::filesystem;


// Three cases: two with references in refs/, one cross-integrator case
// that compares 2x2 block means.
fs::path write_suite(const fs::path& dir, const std::string& res_of_b = "24") {
    const nlohmann::json suite{
        {"defaults", {{"seed", 3}, {"defines", {{"res", "24"}}}}},
        {"cases",
         {{{"name", "a"}, {"scene", SpheresScene}, {"integrator", "normals"}, {"spp", 8}, {"reference", "refs/a.exr"}, {"reference_spp", 64}, {"progressive", true}},
          {{"name", "b"}, {"scene", SpheresScene}, {"integrator", "depth"}, {"spp", 8}, {"reference", "refs/b.exr"}, {"reference_spp", 64},
           {"defines", {{"res", res_of_b}}}},
          {{"name", "c"}, {"scene", SpheresScene}, {"integrator", "normals"}, {"spp", 4}, {"block", 2},
           {"against", {{"integrator", "normals"}, {"spp", 32}}}}}}};
    std::ofstream(dir / "suite.json") << suite.dump(2);
    return dir / "suite.json";
}

ino_t inode(const fs::path& file) {
    struct stat s {};
    return ::stat(file.c_str(), &s) == 0 ? s.st_ino : 0;
}

TEST(RegressCli, MissingReferenceExitsTwoNamingIt) {
    const fs::path dir = fresh_directory("regress-missing");
    const ProcessResult r = run_warpbench("regress --quiet --suite " + quoted(write_suite(dir)));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("refs/a.exr: reference of case 'a' is missing"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--update-references"), std::string::npos);
}

TEST(RegressCli, UpdateReferencesTouchesOnlySelectedCases) {
    const fs::path dir = fresh_directory("regress-update");
    const fs::path suite = write_suite(dir);
    ProcessResult r = run_warpbench("regress --quiet --update-references --only '^a$' --suite " + quoted(suite));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "refs/a.exr"));
    EXPECT_TRUE(fs::exists(dir / "refs/a.json"));
    EXPECT_FALSE(fs::exists(dir / "refs/b.exr")) << "b was not selected";

    r = run_warpbench("regress --quiet --update-references --only '^b$' --suite " + quoted(suite));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string a_before = read_text(dir / "refs/a.exr"), b_before = read_text(dir / "refs/b.exr");
    const auto a_time = fs::last_write_time(dir / "refs/a.exr");

    // A full run without the flag passes and writes no reference.
    r = run_warpbench("regress --quiet --suite " + quoted(suite) + " --json " + quoted(dir / "out/results.json"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_text(dir / "refs/a.exr"), a_before);
    EXPECT_EQ(read_text(dir / "refs/b.exr"), b_before);
    EXPECT_EQ(fs::last_write_time(dir / "refs/a.exr"), a_time);

    // Updating b again leaves a alone, and replaces b's files by renaming
    // complete temporaries over them (new inodes; an in-place rewrite would
    // keep them and could leave a torn file).
    const ino_t a_inode = inode(dir / "refs/a.exr"), b_inode = inode(dir / "refs/b.exr");
    const ino_t b_sidecar_inode = inode(dir / "refs/b.json");
    r = run_warpbench("regress --quiet --update-references --only '^b$' --suite " + quoted(suite));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(fs::last_write_time(dir / "refs/a.exr"), a_time);
    EXPECT_EQ(inode(dir / "refs/a.exr"), a_inode);
    EXPECT_NE(inode(dir / "refs/b.exr"), b_inode);
    EXPECT_NE(inode(dir / "refs/b.json"), b_sidecar_inode);
    const auto sidecar = nlohmann::json::parse(read_text(dir / "refs/b.json"));
    EXPECT_EQ(sidecar.at("case"), "b");
    EXPECT_EQ(sidecar.at("spp"), 64);
    EXPECT_EQ(sidecar.at("width"), 24);
    for (const auto& entry : fs::directory_iterator(dir / "refs"))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "temporary left behind: " << entry.path();
}

TEST(RegressCli, SizeMismatchedReferenceExitsTwo) {
    const fs::path dir = fresh_directory("regress-size");
    ASSERT_EQ(run_warpbench("regress --quiet --update-references --only '^b$' --suite " + quoted(write_suite(dir))).exit_code, 0);
    const ProcessResult r = run_warpbench("regress --quiet --only '^b$' --suite " + quoted(write_suite(dir, "16")));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("refs/b.exr: size 24x24 does not match the 16x16"), std::string::npos) << r.output;
}

TEST(RegressCli, ShardsMergeIntoOneReportAndValidJUnit) {
    const fs::path dir = fresh_directory("regress-shards");
    const fs::path suite = write_suite(dir);
    ASSERT_EQ(run_warpbench("regress --quiet --update-references --only '^[ab]$' --suite " + quoted(suite)).exit_code, 0);
    for (const char* shard : {"1/2", "2/2"}) {
        const std::string json = std::string("shard") + shard[0] + ".json";
        const ProcessResult r = run_warpbench("regress --quiet --suite " + quoted(suite) + " --shard " + shard +
                                              " --json " + quoted(dir / json));
        EXPECT_EQ(r.exit_code, 0) << r.output;
    }
    const auto one = nlohmann::json::parse(read_text(dir / "shard1.json"));
    EXPECT_EQ(one.at("cases").size(), 2u);  // a and c
    const ProcessResult merged = run_warpbench("merge " + quoted(dir / "shard1.json") + " " + quoted(dir / "shard2.json") +
                                               " --report " + quoted(dir / "report") + " --junit " +
                                               quoted(dir / "junit.xml") + " --json " + quoted(dir / "all.json"));
    EXPECT_EQ(merged.exit_code, 0) << merged.output;
    EXPECT_NE(merged.output.find("3 cases: 3 passed"), std::string::npos) << merged.output;
    EXPECT_TRUE(fs::exists(dir / "report/index.html"));
    for (const char* name : {"a", "b", "c"}) {
        EXPECT_TRUE(fs::exists(dir / "report/data" / (std::string(name) + ".js"))) << name;
        EXPECT_TRUE(fs::exists(dir / "report/cases" / name / "error_RSE.png")) << name;
    }
    const std::string junit = read_text(dir / "junit.xml");
    EXPECT_NE(junit.find("tests=\"3\" failures=\"0\" errors=\"0\""), std::string::npos) << junit;
    const ProcessResult lint = validate_junit(dir / "junit.xml");
    EXPECT_EQ(lint.exit_code, 0) << lint.output;

    // The block size survives shard JSON -> merge -> JSON and reaches the report.
    const auto block_of = [](const nlohmann::json& results, const std::string& name) {
        for (const auto& c : results.at("cases"))
            if (c.at("name") == name) return c.at("block_size").get<int>();
        return -1;
    };
    EXPECT_EQ(block_of(one, "c"), 2);
    const auto all = nlohmann::json::parse(read_text(dir / "all.json"));
    EXPECT_EQ(block_of(all, "c"), 2);
    EXPECT_EQ(block_of(all, "a"), 1);
    EXPECT_NE(read_text(dir / "report/index.html").find("means of 2\u00d72 pixel blocks"), std::string::npos);

    // Merging a shard twice is bad input.
    EXPECT_EQ(run_warpbench("merge " + quoted(dir / "shard1.json") + " " + quoted(dir / "shard1.json")).exit_code, 2);
}

TEST(RegressCli, FailingCaseExitsOne) {
    const fs::path dir = fresh_directory("regress-fail");
    const fs::path suite = write_suite(dir);
    ASSERT_EQ(run_warpbench("regress --quiet --update-references --only '^a$' --suite " + quoted(suite)).exit_code, 0);
    // Render a with the depth integrator against the normals reference.
    nlohmann::json changed = nlohmann::json::parse(read_text(suite));
    changed["cases"][0]["integrator"] = "depth";
    std::ofstream(suite) << changed.dump();
    const ProcessResult r = run_warpbench("regress --quiet --only '^a$' --suite " + quoted(suite) + " --junit " +
                                          quoted(dir / "junit.xml"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("FAIL  a"), std::string::npos) << r.output;
    EXPECT_NE(read_text(dir / "junit.xml").find("<failure message="), std::string::npos);
    EXPECT_EQ(validate_junit(dir / "junit.xml").exit_code, 0);
}

TEST(RegressCli, BadSuiteExitsTwo) {
    const fs::path dir = fresh_directory("regress-bad");
    std::ofstream(dir / "suite.json") << R"({"cases": [{"name": "x"}]})";
    const ProcessResult r = run_warpbench("regress --suite " + quoted(dir / "suite.json"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("case 'x'"), std::string::npos) << r.output;
    EXPECT_EQ(run_warpbench("regress --suite " + quoted(dir / "nowhere.json")).exit_code, 2);
}

}  // namespace
}  // namespace wb::testing
