// The runner's SVG plots keep every label inside their own box: long case
// names on the left of the efficiency bars, values after the longest bar,
// and the convergence legend.
#include "validation/report/svg_plots.h"

#include <gtest/gtest.h>

#include <regex>

namespace wb::report {
namespace {

// 11 px text of common sans-serif faces is at most ~0.6 em per character;
// 6.5 px is what the plots reserve (svg_plots.cpp), checked here per element.
constexpr double CharWidth = 6.5;

double svg_width(const std::string& svg) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(svg, m, std::regex("viewBox='0 0 ([0-9.]+) ")));
    return m.empty() ? 0 : std::stod(m[1]);
}

// Every <text> without a transform: its horizontal extent from x, its
// anchor and its length must lie within [0, width].
void expect_text_inside(const std::string& svg) {
    const double width = svg_width(svg);
    const std::regex text("<text class='(\\w+)' x='([0-9.-]+)' y='[0-9.-]+'( text-anchor='(\\w+)')?>([^<]*)</text>");
    int seen = 0;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        const double x = std::stod(m[2]), length = CharWidth * double(m[5].length());
        const std::string anchor = m[4].matched ? m[4].str() : "start";
        const double from = anchor == "end" ? x - length : anchor == "middle" ? x - length / 2 : x;
        EXPECT_GE(from, 0) << "'" << m[5] << "' starts outside the plot";
        EXPECT_LE(from + length, width) << "'" << m[5] << "' ends outside the plot (width " << width << ")";
        ++seen;
    }
    EXPECT_GT(seen, 0);
}

TEST(SvgPlots, EfficiencyBarLabelsAndValuesFit) {
    const std::string svg = bar_chart_svg("efficiency 1 / (relMSE \u00b7 s)", "1/s",
                                          {{"roughglass_smooth-mats-time-long-name", 1234.5, true},
                                           {"cbox", 0.0123, false},
                                           {"furnace_05-ems-time", 98765.4, true}});
    expect_text_inside(svg);
}

TEST(SvgPlots, ConvergenceLegendFits) {
    const std::vector<regress::ConvergencePoint> points{{0.1, 4, 0.5}, {0.2, 8, 0.25}, {0.4, 16, 0.125}};
    const std::string svg =
        convergence_plot_svg("relMSE against time (log-log)",
                             {{"roughglass_smooth-mats-time-long-name", points}, {"a", points}});
    expect_text_inside(svg);
}

}  // namespace
}  // namespace wb::report
