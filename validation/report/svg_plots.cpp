#include "validation/report/svg_plots.h"

#include "validation/report/junit.h"

#include <algorithm>
#include <cmath>

namespace wb::report {

std::string series_color(size_t i) {
    static const char* colors[] = {"#4e9af1", "#f28e2b", "#59c26b", "#e15759", "#b07aa1", "#edc948", "#76b7b2"};
    return colors[i % std::size(colors)];
}

namespace {

// A decade-aligned log axis mapping [low, high] onto [from, to] pixels.
struct LogAxis {
    double low_exponent, high_exponent, from, to;

    LogAxis(double low, double high, double from_px, double to_px) : from(from_px), to(to_px) {
        low_exponent = std::floor(std::log10(low));
        high_exponent = std::ceil(std::log10(high));
        if (high_exponent <= low_exponent) high_exponent = low_exponent + 1;
    }
    double operator()(double v) const {
        return from + (std::log10(v) - low_exponent) / (high_exponent - low_exponent) * (to - from);
    }
};

std::string decade_label(int exponent) {
    if (exponent >= -2 && exponent <= 3) return fmt::format("{:g}", std::pow(10.0, exponent));
    return fmt::format("1e{}", exponent);
}

// Width in pixels that a label needs at the plots' 11 px font: an upper
// bound of 6.5 px per character (the widest lowercase letters and digits
// of common sans-serif faces are about 0.6 em), so that no label is clipped
// by the edge of its SVG.
double label_width(const std::string& label) { return 6.5 * double(label.size()); }

bool plottable(const regress::ConvergencePoint& p) { return p.seconds > 0 && p.relmse > 0 && std::isfinite(p.relmse); }

std::string grid(const LogAxis& x, const LogAxis& y, double left, double right, double top, double bottom) {
    std::string svg;
    for (int e = int(x.low_exponent); e <= int(x.high_exponent); ++e) {
        const double px = x(std::pow(10.0, e));
        svg += fmt::format("<line class='grid' x1='{0:.1f}' x2='{0:.1f}' y1='{1}' y2='{2}'/>"
                           "<text class='tick' x='{0:.1f}' y='{3}' text-anchor='middle'>{4}</text>",
                           px, top, bottom, bottom + 14, decade_label(e));
    }
    for (int e = int(y.low_exponent); e <= int(y.high_exponent); ++e) {
        const double py = y(std::pow(10.0, e));
        svg += fmt::format("<line class='grid' x1='{1}' x2='{2}' y1='{0:.1f}' y2='{0:.1f}'/>"
                           "<text class='tick' x='{3}' y='{4:.1f}' text-anchor='end'>{5}</text>",
                           py, left, right, left - 5, py + 4, decade_label(e));
    }
    return svg;
}

}  // namespace

std::string convergence_plot_svg(const std::string& title, const std::vector<PlotSeries>& series) {
    double legend_width = 0;
    for (const PlotSeries& s : series) legend_width = std::max(legend_width, 14 + label_width(s.label));
    // The legend sits right of the plot area, never over the curves or cut off.
    const double plot_width = 460, height = 290, left = 58, right = plot_width - 12, top = 30, bottom = height - 40;
    const double width = plot_width + legend_width;
    double t_low = INFINITY, t_high = 0, e_low = INFINITY, e_high = 0;
    for (const PlotSeries& s : series)
        for (const auto& p : s.points)
            if (plottable(p)) {
                t_low = std::min(t_low, p.seconds), t_high = std::max(t_high, p.seconds);
                e_low = std::min(e_low, p.relmse), e_high = std::max(e_high, p.relmse);
            }
    std::string svg = fmt::format("<svg class='plot' viewBox='0 0 {} {}' width='{}' height='{}' role='img'>"
                                  "<text class='plot-title' x='{}' y='18'>{}</text>",
                                  width, height, width, height, left, xml_escape(title));
    if (t_high <= 0) return svg + fmt::format("<text class='tick' x='{}' y='{}'>no data</text></svg>", left, height / 2);
    const LogAxis x(t_low, t_high, left, right), y(e_low, e_high, bottom, top);
    svg += grid(x, y, left, right, top, bottom);
    svg += fmt::format("<text class='axis' x='{}' y='{}' text-anchor='middle'>seconds</text>", (left + right) / 2,
                       height - 6);
    svg += fmt::format("<text class='axis' transform='translate(14 {}) rotate(-90)' text-anchor='middle'>relMSE</text>",
                       (top + bottom) / 2);
    for (size_t i = 0; i < series.size(); ++i) {
        std::string path, dots;
        for (const auto& p : series[i].points) {
            if (!plottable(p)) continue;
            path += fmt::format("{}{:.1f},{:.1f}", path.empty() ? "M" : " L", x(p.seconds), y(p.relmse));
            dots += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='3' fill='{}'><title>{}: {:.3g} s, {} spp, relMSE {:.3g}</title></circle>",
                                x(p.seconds), y(p.relmse), series_color(i), xml_escape(series[i].label), p.seconds,
                                p.spp, p.relmse);
        }
        svg += fmt::format("<path d='{}' fill='none' stroke='{}' stroke-width='2'/>{}", path, series_color(i), dots);
        svg += fmt::format("<rect x='{}' y='{}' width='10' height='10' fill='{}'/><text class='legend' x='{}' y='{}'>{}</text>",
                           right + 8, top + 6 + 16 * double(i), series_color(i), right + 22, top + 15 + 16 * double(i),
                           xml_escape(series[i].label));
    }
    // The 1/t slope every unbiased Monte Carlo estimator follows eventually.
    if (!series.empty() && !series[0].points.empty() && plottable(series[0].points.back())) {
        const auto& p = series[0].points.back();
        const double t0 = std::pow(10.0, x.low_exponent), t1 = std::pow(10.0, x.high_exponent);
        const double e0 = p.relmse * p.seconds / t0, e1 = p.relmse * p.seconds / t1;
        svg += fmt::format("<clipPath id='clip{0}'><rect x='{1}' y='{2}' width='{3}' height='{4}'/></clipPath>"
                           "<line class='guide' clip-path='url(#clip{0})' x1='{5:.1f}' y1='{6:.1f}' x2='{7:.1f}' y2='{8:.1f}'/>",
                           std::hash<std::string>{}(title) % 100000, left, top, right - left, bottom - top, x(t0),
                           y(e0), x(t1), y(e1));
    }
    return svg + "</svg>";
}

std::string bar_chart_svg(const std::string& title, const std::string& unit, const std::vector<Bar>& bars) {
    double low = INFINITY, high = 0, label_room = 0, value_room = 0;
    for (const Bar& b : bars) {
        if (b.value > 0 && std::isfinite(b.value)) low = std::min(low, b.value), high = std::max(high, b.value);
        label_room = std::max(label_room, label_width(b.label));
        value_room = std::max(value_room, label_width(fmt::format("{:.3g}", b.value)));
    }
    // Names on the left and values after the longest bar both fit inside.
    const double row = 22, left = 16 + label_room, right = left + 270, top = 30;
    const double height = top + row * double(bars.size()) + 30, width = right + 8 + value_room;
    std::string svg = fmt::format("<svg class='plot' viewBox='0 0 {} {}' width='{}' height='{}' role='img'>"
                                  "<text class='plot-title' x='10' y='18'>{}</text>",
                                  width, height, width, height, xml_escape(title));
    if (high <= 0) return svg + "</svg>";
    const LogAxis x(low / 2, high, left, right);
    for (int e = int(x.low_exponent); e <= int(x.high_exponent); ++e) {
        const double px = x(std::pow(10.0, e));
        svg += fmt::format("<line class='grid' x1='{0:.1f}' x2='{0:.1f}' y1='{1}' y2='{2}'/>"
                           "<text class='tick' x='{0:.1f}' y='{3}' text-anchor='middle'>{4}</text>",
                           px, top - 4, height - 26, height - 12, decade_label(e));
    }
    for (size_t i = 0; i < bars.size(); ++i) {
        const Bar& b = bars[i];
        const double y = top + row * double(i);
        const double w = b.value > 0 ? std::max(1.0, x(b.value) - left) : 0;
        svg += fmt::format("<text class='legend' x='{}' y='{:.1f}' text-anchor='end'>{}</text>"
                           "<rect class='{}' x='{}' y='{:.1f}' width='{:.1f}' height='{}'><title>{}: {:.4g} {}</title></rect>"
                           "<text class='tick' x='{:.1f}' y='{:.1f}'>{:.3g}</text>",
                           left - 6, y + 14, xml_escape(b.label), b.passed ? "bar" : "bar bar-fail", left, y + 3, w,
                           row - 6, xml_escape(b.label), b.value, xml_escape(unit), left + w + 4, y + 14, b.value);
    }
    return svg + "</svg>";
}

}  // namespace wb::report
