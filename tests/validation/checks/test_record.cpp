// Check records as JSON: chi2 records carry their histograms for the report.
#include "validation/checks/record.h"

#include <gtest/gtest.h>

namespace wb::checks {
namespace {

stats::Chi2Result small_result() {
    stats::Chi2Result r;
    r.res_x = 3;
    r.res_y = 2;
    r.observed = {10, 0, 123456, 7, 8, 9};
    r.expected = {9.87654321, 0, 123400.4, 7.5, 8.25, 1.0 / 3.0};
    r.domain = "upper hemisphere";
    r.accepted = true;
    r.p_value = 0.3;
    return r;
}

TEST(CheckRecordJson, Chi2RecordCarriesItsHistogram) {
    const nlohmann::json j = to_json(chi2_record("warp square", small_result()));
    ASSERT_TRUE(j.contains("histogram"));
    const nlohmann::json& h = j["histogram"];
    EXPECT_EQ(h.at("res"), nlohmann::json({3, 2}));
    EXPECT_EQ(h.at("domain"), "upper hemisphere");
    // Four significant digits, enough for a heatmap and short in JSON.
    EXPECT_EQ(h.at("observed"), nlohmann::json({10, 0, 123500, 7, 8, 9}));
    EXPECT_EQ(h.at("expected").dump(), "[9.877,0,123400,7.5,8.25,0.3333]");
}

TEST(CheckRecordJson, IncompleteOrMissingHistogramsAreLeftOut) {
    stats::Chi2Result early = small_result();
    early.expected.clear();  // a test that failed before integrating the density
    EXPECT_FALSE(to_json(chi2_record("warp square", early)).contains("histogram"));
    CheckRecord stability;
    stability.name = "stability diffuse theta=0";
    stability.kind = "stability";
    EXPECT_FALSE(to_json(stability).contains("histogram"));
}

}  // namespace
}  // namespace wb::checks
