#include "validation/regress/convergence.h"
#include "validation/regress/selection.h"
#include "validation/regress/suite.h"

#include "cli_process.h"

#include <gtest/gtest.h>

#include <fstream>

namespace wb::regress {
namespace {

namespace fs = std::filesystem;

fs::path write_suite(const std::string& name, const std::string& text) {
    const fs::path dir = wb::testing::fresh_directory("suite-" + name);
    std::ofstream(dir / "suite.json") << text;
    return dir / "suite.json";
}

TEST(Suite, ReadsCasesWithDefaultsAndResolvesPaths) {
    const fs::path file = write_suite("ok", R"({
      "defaults": {"seed": 7, "alpha": 0.05, "defines": {"res": "32"}},
      "cases": [
        {"name": "a", "scene": "s/a.xml", "integrator": "path", "spp": 16, "reference": "s/ref.exr", "progressive": true},
        {"name": "b", "scene": "s/a.xml", "integrator": "direct", "seconds": 0.5, "against": {"integrator": "path", "spp": 64}}
      ]})");
    const Suite suite = load_suite(file.string());
    ASSERT_EQ(suite.cases.size(), 2u);
    const SuiteCase& a = suite.cases[0];
    EXPECT_EQ(a.scene, (file.parent_path() / "s/a.xml").string());
    EXPECT_EQ(*a.reference, (file.parent_path() / "s/ref.exr").string());
    EXPECT_EQ(a.test.seed, 7u);
    EXPECT_EQ(a.test.budget.spp, 16u);
    EXPECT_EQ(a.reference_render.budget.spp, 1024u);
    EXPECT_NE(a.reference_render.seed, a.test.seed);
    EXPECT_DOUBLE_EQ(a.thresholds.alpha, 0.05);
    EXPECT_EQ(a.defines.at("res"), "32");
    EXPECT_TRUE(a.progressive);
    const SuiteCase& b = suite.cases[1];
    ASSERT_TRUE(b.is_cross());
    EXPECT_DOUBLE_EQ(b.test.budget.seconds, 0.5);
    EXPECT_EQ(b.against->integrator, "path");
    EXPECT_NE(b.against->seed, b.test.seed);
}

TEST(Suite, RejectsBadCasesNamingThem) {
    const auto message_of = [](const std::string& text) {
        try {
            load_suite(write_suite("bad", text).string());
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message_of(R"({"cases": [{"name": "x", "scene": "a.xml", "spp": 4}]})").find("case 'x'"), std::string::npos);
    EXPECT_NE(message_of(R"({"cases": [{"name": "x", "scene": "a.xml", "spp": 4, "seconds": 1, "reference": "r.exr"}]})")
                  .find("exactly one positive budget"),
              std::string::npos);
    EXPECT_NE(message_of(R"({"cases": [{"name": "x", "scene": "a.xml", "spp": 4, "reference": "r.exr", "colour": 1}]})")
                  .find("unknown key \"colour\""),
              std::string::npos);
    EXPECT_NE(message_of(R"({"cases": [{"name": "a b", "scene": "a.xml", "spp": 4, "reference": "r.exr"}]})").find("name"),
              std::string::npos);
    const std::string twice = R"({"cases": [{"name": "x", "scene": "a.xml", "spp": 4, "reference": "r.exr"},
                                            {"name": "x", "scene": "a.xml", "spp": 4, "reference": "r.exr"}]})";
    EXPECT_NE(message_of(twice).find("appears twice"), std::string::npos);
    EXPECT_NE(message_of("{not json").find("not valid JSON"), std::string::npos);
}

TEST(Selection, ShardsPartitionTheSuiteDeterministically) {
    Suite suite;
    for (int i = 0; i < 7; ++i) suite.cases.push_back(SuiteCase{.name = "case" + std::to_string(i)});
    std::vector<std::string> seen;
    for (int k = 1; k <= 3; ++k)
        for (const SuiteCase& c : select_cases(suite, parse_shard(std::to_string(k) + "/3"), "")) seen.push_back(c.name);
    std::sort(seen.begin(), seen.end());
    ASSERT_EQ(seen.size(), 7u);
    EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end());
    EXPECT_EQ(select_cases(suite, parse_shard("2/3"), "")[0].name, "case1");
    EXPECT_EQ(select_cases(suite, {}, "^case[35]$").size(), 2u);
    EXPECT_THROW(parse_shard("0/3"), InputError);
    EXPECT_THROW(parse_shard("4/3"), InputError);
    EXPECT_THROW(parse_shard("1-3"), InputError);
    EXPECT_THROW(select_cases(suite, {}, "(["), InputError);
}

TEST(Convergence, LadderEndsAtTheBudget) {
    const std::vector<Budget> spp = progressive_ladder({20, 0});
    ASSERT_EQ(spp.size(), 6u);  // 1 2 4 8 16 20
    EXPECT_EQ(spp.front().spp, 1u);
    EXPECT_EQ(spp.back().spp, 20u);
    const std::vector<Budget> time = progressive_ladder({0, 1.6});
    EXPECT_DOUBLE_EQ(time.front().seconds, 0.1);
    EXPECT_DOUBLE_EQ(time.back().seconds, 1.6);
}

TEST(Convergence, InterpolatesLogLogAndExtrapolatesAsOneOverT) {
    const std::vector<ConvergencePoint> log{{1.0, 1, 1.0}, {4.0, 4, 0.25}};
    EXPECT_NEAR(relmse_at(log, 2.0), 0.5, 1e-12);
    EXPECT_NEAR(relmse_at(log, 8.0), 0.125, 1e-12);
    EXPECT_NEAR(relmse_at(log, 0.5), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(efficiency(0.25, 4.0), 1.0);
    EXPECT_DOUBLE_EQ(efficiency(0.0, 4.0), 0.0);
}

}  // namespace
}  // namespace wb::regress
