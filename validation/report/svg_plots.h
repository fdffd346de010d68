// Plots written by the runner as inline SVG: no plotting library, no
// network, and they print and scale crisply (docs/report.md says why).
#pragma once

#include "validation/regress/convergence.h"

#include <string>
#include <vector>

namespace wb::report {

struct PlotSeries {
    std::string label;
    std::vector<regress::ConvergencePoint> points;
};

// relMSE against seconds on log-log axes, one line per series, with a
// dashed 1/t guide through the first series' last point.
std::string convergence_plot_svg(const std::string& title, const std::vector<PlotSeries>& series);

struct Bar {
    std::string label;
    double value = 0;
    bool passed = true;
};

// Horizontal bars on a log axis (efficiencies span decades).
std::string bar_chart_svg(const std::string& title, const std::string& unit, const std::vector<Bar>& bars);

// The categorical colour of series i (shared by plots and tables).
std::string series_color(size_t i);

}  // namespace wb::report
