#include "renderer/integrators/zoo/mis_zoo.h"
#include "validation/checks/mis_checks.h"

#include <gtest/gtest.h>

namespace wb::checks {
namespace {

TEST(MisChecks, EveryCombiningIntegratorIsFound) {
    std::vector<std::string> names;
    for (const auto& m : mis_integrators()) names.push_back(m.name);
    for (const char* expected : {"path_mis", "path", "direct"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
    // BSDF sampling or light sampling alone has nothing to combine.
    EXPECT_EQ(std::find(names.begin(), names.end(), "path_mats"), names.end());
}

TEST(MisChecks, IntegratorWeightsSumToOne) {
    const auto scene = make_mis_scene();
    for (const auto& m : mis_integrators())
        for (const char* bsdf : {"diffuse", "roughconductor"}) {
            const CheckOutcome o = check_mis_partition(*scene, m.rule, make_bsdf_setup(bsdf, {}), 500, 1);
            EXPECT_TRUE(o.passed) << m.name << " " << bsdf << ": " << o.reason;
            EXPECT_GT(o.samples, 100u);
            EXPECT_LT(o.statistic, 1e-3);
        }
}

TEST(MisChecks, BalanceOnOneSidePowerOnTheOtherIsCaught) {
    const auto scene = make_mis_scene();
    for (const auto& e : mis_zoo::catalog()) {
        const CheckOutcome o = check_mis_partition(*scene, e.rule, make_bsdf_setup("diffuse", {}), 500, 1);
        EXPECT_FALSE(o.passed) << e.name;
        EXPECT_NE(o.reason.find("w_light + w_bsdf"), std::string::npos) << o.reason;
    }
}

}  // namespace
}  // namespace wb::checks
