#include "validation/checks/warp_checks.h"

#include "run_chi2_case.h"

#include "renderer/core/log.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::checks;
using wb::test::run;

TEST(WarpChecks, EveryCorrectWarpPassesAndEveryZooWarpIsCaught) {
    int zoo = 0;
    for (const WarpConfiguration& w : warp_suite()) {
        const Chi2Case c = make_warp_case(w.name, ParamList(w.params), w.theta_deg, 0, 5);
        const stats::Chi2Result r = run(c, 50000, 5);
        // Sidak over the suite at family level 0.01 is ~1.5e-4.
        if (w.zoo) {
            ++zoo;
            EXPECT_LT(r.p_value, 1e-10) << c.name;
        } else {
            EXPECT_GE(r.p_value, 1e-4) << c.name << ": " << r.reason;
        }
    }
    EXPECT_EQ(zoo, 4);
}

TEST(WarpChecks, AWrongPdfIsRejected) {
    // Cosine-hemisphere samples judged against the uniform-hemisphere pdf,
    // the first entry of the bug zoo, built here from the correct warps.
    Chi2Case c = make_warp_case("cosine_hemisphere", ParamList(), 0, 0, 1);
    const Chi2Case uniform = make_warp_case("uniform_hemisphere", ParamList(), 0, 0, 1);
    c.pdf = uniform.pdf;
    const stats::Chi2Result r = run(c, 50000, 1);
    EXPECT_FALSE(r.accepted);
    EXPECT_LT(r.p_value, 1e-10);
}

TEST(WarpChecks, SharpMicrofacetWarpsUseTheLobeDomain) {
    const Chi2Case c = make_warp_case("beckmann", ParamList(std::map<std::string, std::string>{{"alpha", "0.001"}}), 0, 0, 1);
    EXPECT_NE(c.domain->name().find("split"), std::string::npos);
    const stats::Chi2Result r = run(c, 100000, 2);
    EXPECT_TRUE(r.accepted) << r.reason;
    EXPECT_GT(r.dof, 500);
}

TEST(WarpChecks, BadNamesAndParametersAreInputErrors) {
    EXPECT_THROW(make_warp_case("no_such_warp", ParamList(), 0, 0, 0), InputError);
    EXPECT_THROW(make_warp_case("beckmann", ParamList(std::map<std::string, std::string>{{"alpha", "x"}}), 0, 0, 0), InputError);
    EXPECT_THROW(make_warp_case("square", ParamList(std::map<std::string, std::string>{{"alpha", "0.1"}}), 0, 0, 0), InputError);
}

TEST(WarpChecks, CommandLineExitCodes) {
    const std::string cli = WARPBENCH_CLI;
    EXPECT_EQ(std::system((cli + " chi2 --warp cosine_hemisphere --samples 20000 > /dev/null").c_str()), 0);
    EXPECT_EQ(WEXITSTATUS(std::system((cli + " chi2 --warp nope > /dev/null 2>&1").c_str())), 2);
    EXPECT_EQ(WEXITSTATUS(std::system((cli + " chi2 --bsdf diffuse --warp square > /dev/null 2>&1").c_str())), 2);
}
