#include "validation/regress/convergence.h"

#include <algorithm>
#include <cmath>

namespace wb::regress {

std::vector<Budget> progressive_ladder(const Budget& budget) {
    std::vector<Budget> ladder;
    if (budget.spp > 0) {
        for (uint32_t spp = 1; spp < budget.spp; spp *= 2) ladder.push_back({spp, 0});
    } else {
        for (int k = 4; k >= 1; --k) ladder.push_back({0, budget.seconds / double(1 << k)});
    }
    ladder.push_back(budget);
    return ladder;
}

double efficiency(double relmse, double seconds) {
    const double product = relmse * seconds;
    return product > 0 && std::isfinite(product) ? 1.0 / product : 0.0;
}

double relmse_at(const std::vector<ConvergencePoint>& log, double seconds) {
    std::vector<ConvergencePoint> points;
    for (const ConvergencePoint& p : log)
        if (p.seconds > 0 && p.relmse > 0 && std::isfinite(p.relmse)) points.push_back(p);
    if (points.empty() || seconds <= 0) return 0;
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.seconds < b.seconds; });
    if (seconds <= points.front().seconds) return points.front().relmse * points.front().seconds / seconds;
    if (seconds >= points.back().seconds) return points.back().relmse * points.back().seconds / seconds;
    const auto upper = std::upper_bound(points.begin(), points.end(), seconds,
                                        [](double t, const ConvergencePoint& p) { return t < p.seconds; });
    const ConvergencePoint& a = *(upper - 1);
    const ConvergencePoint& b = *upper;
    const double f = std::log(seconds / a.seconds) / std::log(b.seconds / a.seconds);
    return std::exp((1 - f) * std::log(a.relmse) + f * std::log(b.relmse));
}

}  // namespace wb::regress
