#include "validation/checks/chi2_request.h"

#include "renderer/core/log.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::checks;

TEST(Chi2Request, AcceptsACorrectBsdfAndRejectsItsZooVariant) {
    Chi2Request request;
    request.bsdf = "roughconductor";
    request.params = {{"alpha", "0.3"}};
    request.theta_deg = 40;
    request.samples = 100000;
    request.seed = 2;
    const Chi2Case good = make_chi2_case(request);
    EXPECT_EQ(good.res_y, 20);
    EXPECT_EQ(good.res_x, 40);
    EXPECT_TRUE(run_chi2(good, request).accepted);

    request.bsdf = "zoo/ggx_alpha_squared";
    request.params.emplace_back("distribution", "ggx");
    const stats::Chi2Result bad = run_chi2(make_chi2_case(request), request);
    EXPECT_FALSE(bad.accepted);
    EXPECT_LT(bad.p_value, 1e-6);
}

TEST(Chi2Request, SharpLobesUseTheLobeDomainAndResolutionOverrides) {
    Chi2Request request;
    request.bsdf = "roughdielectric";
    request.params = {{"alpha", "0.001"}};
    request.theta_deg = 60;
    EXPECT_EQ(make_chi2_case(request).domain->name().rfind("split", 0), 0u);
    request.resolution = 8;
    const Chi2Case c = make_chi2_case(request);
    EXPECT_EQ(c.res_y, 8);
    EXPECT_EQ(c.res_x, c.domain->spherical() ? 16 : 8);
}

TEST(Chi2Request, WarpsTakeTheirParametersAndReportUnknownOnes) {
    Chi2Request request;
    request.warp = "uniform_spherical_cap";
    request.params = {{"cos_theta_max", "0.3"}};
    request.samples = 50000;
    EXPECT_TRUE(run_chi2(make_chi2_case(request), request).accepted);
    request.params.emplace_back("colour", "red");
    EXPECT_THROW(make_chi2_case(request), InputError);
    request.bsdf = "diffuse";
    EXPECT_THROW(make_chi2_case(request), InputError);  // both a warp and a BSDF
}

TEST(Chi2Request, EmittersAreTestedFromTheirReferencePoint) {
    Chi2Request request;
    request.emitter = "rectangle";
    request.params = {{"size", "1"}, {"distance", "2"}, {"tilt", "0"}};
    request.theta_deg = 88.5f;  // grazing: the chart of the light's plane
    request.samples = 100000;
    request.seed = 3;
    const Chi2Case grazing = make_chi2_case(request);
    EXPECT_EQ(grazing.domain->name(), "plane of the light");
    EXPECT_TRUE(run_chi2(grazing, request).accepted);
    request.emitter = "zoo/area_pdf_area_measure";
    EXPECT_FALSE(run_chi2(make_chi2_case(request), request).accepted);
    request.params.emplace_back("alpha", "0.1");
    EXPECT_THROW(make_chi2_case(request), InputError);
    request.bsdf = "diffuse";
    EXPECT_THROW(make_chi2_case(request), InputError);
    request.bsdf.clear();
    request.emitter = "point";
    request.params = {};
    EXPECT_THROW(make_chi2_case(request), InputError);
}
