#include "validation/checks/lobe_domain.h"

#include <algorithm>
#include <vector>

namespace wb::checks {
namespace {

constexpr int PilotSamples = 4096;
// Pilot streams start far above any stream index a test uses.
constexpr uint64_t PilotStream = uint64_t(1) << 40;

}  // namespace

std::optional<double> pilot_lobe_width(const stats::SampleFunction& sample, const stats::Vec3& centre, bool upper,
                                       uint64_t seed) {
    // With k = 1 the chart's row is y = 2 v / (v + 1), so v = y / (2 - y).
    const auto unit_chart = stats::make_hemisphere_domain(centre, 1.0, upper);
    IndependentSampler sampler(1, seed);
    sampler.start_stream(PilotStream);
    std::vector<double> widths;
    for (int i = 0; i < PilotSamples; ++i) {
        const stats::Sample s = sample(sampler);
        if (s.absorbed || !s.point.allFinite()) continue;
        if (const auto p = unit_chart->to_param(s.point)) widths.push_back(p->y() / (2 - p->y()));
    }
    if (widths.empty()) return std::nullopt;
    auto middle = widths.begin() + widths.size() / 2;
    std::nth_element(widths.begin(), middle, widths.end());
    // Narrower than float can resolve is pointless; wider than the disk too.
    return std::clamp(*middle, 1e-12, 1.0);
}

std::unique_ptr<stats::Domain> make_lobe_domain(const stats::SampleFunction& sample, const stats::Vec3& upper_centre,
                                                const stats::Vec3& lower_centre, uint64_t seed) {
    const double k_upper = pilot_lobe_width(sample, upper_centre, true, seed).value_or(1.0);
    const double k_lower = pilot_lobe_width(sample, lower_centre, false, seed).value_or(1.0);
    return stats::make_split_sphere_domain(stats::make_hemisphere_domain(upper_centre, k_upper, true),
                                           stats::make_hemisphere_domain(lower_centre, k_lower, false));
}

}  // namespace wb::checks
