// The histogram view shows what the engine computed: for a correct BSDF the
// observed and expected panels look alike and the banner is green; for a zoo
// variant they visibly differ and the banner is red.
#include "gui_runner.h"

#include <gtest/gtest.h>

namespace wb::test {
namespace {

struct HistogramShot {
    Screenshot shot;
    double panel_difference = 0;  // mean |observed - expected| pixel difference, 0..255
    bool banner_green = false, banner_red = false;
};

HistogramShot histogram(const std::string& name, const std::string& selection) {
    HistogramShot h;
    h.shot = take_screenshot(name, "--view histogram --seed 3 " + selection);
    const Rect observed = h.shot.region("histogram.observed"), expected = h.shot.region("histogram.expected");
    EXPECT_GT(observed.width, 100) << h.shot.output << h.shot.regions.dump();
    EXPECT_EQ(observed.width, expected.width);
    EXPECT_EQ(observed.height, expected.height);
    h.panel_difference = h.shot.mean_abs_difference(observed, expected);
    // The banner's left edge, below the text.
    Rect banner = h.shot.region("histogram.banner");
    banner.x += 2;
    banner.width = 8;
    const auto c = h.shot.mean_color(banner);
    h.banner_green = c[1] > c[0] + 40 && c[1] > c[2] + 40;
    h.banner_red = c[0] > c[1] + 60 && c[0] > c[2] + 60;
    return h;
}

bool verdict(const Screenshot& s) { return s.regions.value("histogram.banner.good", false); }

TEST(GuiHistogramView, CorrectRoughDielectricPanelsAgreeAndTheBannerIsGreen) {
    const HistogramShot h = histogram("rd_0.3", "--bsdf roughdielectric --param alpha=0.3 --theta 40 --samples 262144");
    ASSERT_EQ(h.shot.exit_code, 0) << h.shot.output;
    EXPECT_TRUE(verdict(h.shot));
    EXPECT_TRUE(h.banner_green);
    EXPECT_FALSE(h.banner_red);
    EXPECT_LT(h.panel_difference, 6.0);
    EXPECT_GT(h.shot.variance(h.shot.region("histogram.observed")), 100.0);
}

TEST(GuiHistogramView, SharpLobeInTheLobeDomainAgrees) {
    const HistogramShot h = histogram("rd_0.001", "--bsdf roughdielectric --param alpha=0.001 --theta 40 --samples 1048576");
    ASSERT_EQ(h.shot.exit_code, 0) << h.shot.output;
    EXPECT_TRUE(verdict(h.shot));
    EXPECT_TRUE(h.banner_green);
    EXPECT_LT(h.panel_difference, 6.0);
}

// A zoo variant against its correct counterpart at the same settings: the
// panels of the zoo variant differ several times more.
void expect_zoo_differs(const std::string& zoo, const std::string& correct, const std::string& settings) {
    const HistogramShot bad = histogram("zoo", "--bsdf " + zoo + " " + settings);
    const HistogramShot good = histogram("zoo_counterpart", "--bsdf " + correct + " " + settings);
    ASSERT_EQ(bad.shot.exit_code, 0) << bad.shot.output;
    ASSERT_EQ(good.shot.exit_code, 0) << good.shot.output;
    EXPECT_FALSE(verdict(bad.shot));
    EXPECT_TRUE(bad.banner_red);
    EXPECT_FALSE(bad.banner_green);
    EXPECT_TRUE(verdict(good.shot));
    EXPECT_TRUE(good.banner_green);
    EXPECT_GT(bad.panel_difference, 3 * good.panel_difference) << zoo << " vs " << correct;
    EXPECT_GT(bad.panel_difference, 4.0);
}

TEST(GuiHistogramView, MicrofacetPdfSwappedPanelsDifferAndTheBannerIsRed) {
    expect_zoo_differs("zoo/microfacet_pdf_swapped", "microfacet", "--theta 50 --samples 262144");
}

TEST(GuiHistogramView, DiffuseUniformPdfPanelsDifferAndTheBannerIsRed) {
    expect_zoo_differs("zoo/diffuse_uniform_pdf", "diffuse", "--theta 30 --samples 262144");
}

TEST(GuiHistogramView, UnknownBSDFShowsTheEnginesError) {
    const Screenshot s = take_screenshot("unknown_bsdf", "--view histogram --bsdf no_such_bsdf");
    ASSERT_EQ(s.exit_code, 0) << s.output;
    EXPECT_FALSE(s.regions.contains("histogram.observed"));
    // No verdict of the test: the banner says it could not run, in red.
    EXPECT_FALSE(s.regions.value("histogram.banner.good", true));
}

}  // namespace
}  // namespace wb::test
