#include "validation/checks/nori_tests.h"

#include "renderer/core/log.h"
#include "renderer/scene/scene.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::checks;

namespace {

std::string data(const std::string& name) { return std::string(WARPBENCH_SOURCE_DIR) + "/tests/validation/checks/data/" + name; }

}  // namespace

TEST(NoriTests, Chi2TestFileRunsEveryBsdfTestCountTimes) {
    const auto root = parse_scene_file(data("chi2test-microfacet.xml"));
    const std::vector<CheckRecord> records = run_nori_test(*root, 1);
    ASSERT_EQ(records.size(), 9u);  // 3 bsdfs x testCount 3
    for (const CheckRecord& r : records) {
        EXPECT_EQ(r.kind, "chi2");
        EXPECT_EQ(r.samples, 100000u);
        EXPECT_TRUE(r.passed) << r.name << ": " << r.reason;
    }
}

TEST(NoriTests, TTestFileComparesMeansWithReferences) {
    const auto root = parse_scene_file(data("ttest-bsdf.xml"));
    const std::vector<CheckRecord> records = run_nori_test(*root, 1);
    ASSERT_EQ(records.size(), 8u);
    for (const CheckRecord& r : records) EXPECT_TRUE(r.passed) << r.name << ": " << r.reason;

    // The same file with a wrong reference fails that test only.
    root->props.remove("references");
    root->props.set("references", std::string("0.5, 0.5, 0.6, 0.5, 1, 1, 1, 1"));
    const std::vector<CheckRecord> wrong = run_nori_test(*root, 1);
    int failed = 0;
    for (const CheckRecord& r : wrong) failed += !r.passed;
    EXPECT_EQ(failed, 1);
    EXPECT_FALSE(wrong[2].passed);

    root->props.remove("references");
    root->props.set("references", std::string("0.5, 0.5"));
    EXPECT_THROW(run_nori_test(*root, 1), InputError);
}
