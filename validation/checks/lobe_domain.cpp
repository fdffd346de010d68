#include "validation/checks/lobe_domain.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace wb::checks {
namespace {

constexpr int PilotSamples = 4096;
// A component with fewer pilot samples in the hemisphere has a median too
// noisy to rely on (and carries too little of the density to matter).
constexpr size_t MinComponentSamples = 64;

double median(std::vector<double>& v) {
    auto middle = v.begin() + v.size() / 2;
    std::nth_element(v.begin(), middle, v.end());
    return *middle;
}
// Pilot streams start far above any stream index a test uses.
constexpr uint64_t PilotStream = uint64_t(1) << 40;

std::vector<stats::Sample> pilot_samples(const stats::SampleBatchFunction& sample, uint64_t seed) {
    IndependentSampler sampler(1, seed);
    sampler.start_stream(PilotStream);
    stats::SampleColumns columns(PilotSamples);
    sample(sampler, PilotSamples, columns);
    std::vector<stats::Sample> samples(PilotSamples);
    for (size_t i = 0; i < PilotSamples; ++i) samples[i] = columns.get(i);
    return samples;
}

}  // namespace

std::optional<double> pilot_lobe_width(const stats::SampleBatchFunction& sample, const stats::Vec3& centre, bool upper,
                                       uint64_t seed) {
    // With k = 1 the chart's row is y = 2 v / (v + 1), so v = y / (2 - y).
    const auto unit_chart = stats::make_hemisphere_domain(centre, 1.0, upper);
    std::map<int, std::vector<double>> widths;  // ordered: the result does not depend on hashing
    std::vector<double> all;
    for (const stats::Sample& s : pilot_samples(sample, seed)) {
        if (s.absorbed || !s.point.allFinite()) continue;
        if (const auto p = unit_chart->to_param(s.point)) {
            widths[s.component].push_back(p->y() / (2 - p->y()));
            all.push_back(widths[s.component].back());
        }
    }
    if (all.empty()) return std::nullopt;
    double width = median(all);
    for (auto& [component, w] : widths)
        if (w.size() >= MinComponentSamples) width = std::min(width, median(w));
    // Narrower than float can resolve is pointless; wider than the disk too.
    return std::clamp(width, 1e-12, 1.0);
}

std::optional<ConeSpread> pilot_cone_spread(const stats::SampleBatchFunction& sample, const stats::Vec3& centre,
                                            uint64_t seed) {
    const stats::Vec3 c = centre.normalized();
    std::vector<double> u;
    for (const stats::Sample& s : pilot_samples(sample, seed)) {
        if (s.absorbed || !s.point.allFinite()) continue;
        // 1 - cos = |d - c|^2 / 2 keeps its digits for directions close to c.
        u.push_back((s.point.normalized() - c).squaredNorm() / 2);
    }
    if (u.empty()) return std::nullopt;
    const double largest = *std::max_element(u.begin(), u.end());
    return ConeSpread{std::clamp(median(u), 1e-12, 2.0), std::clamp(largest, 1e-12, 2.0)};
}

std::unique_ptr<stats::Domain> make_cone_domain(const stats::SampleBatchFunction& sample, const stats::Vec3& centre,
                                                int rows, uint64_t seed) {
    const auto spread = pilot_cone_spread(sample, centre, seed);
    if (!spread) return stats::make_warped_sphere_domain(centre, 1.0);
    double k = spread->median;
    // Rows are circles around the centre, and a sphere light's outline is
    // one of them (u = 1 - cos theta_max). The cubature does not see an edge
    // that runs along a rectangle within 2.5 % of its side (outside the
    // outermost Genz-Malik points) and then integrates it as if smooth: with
    // the median alone, a far sphere's pdf integrated to 1.0009 for 1 seed
    // in 3. So k is chosen to put the outermost pilot sample (within ~1/4096
    // in u of the outline) a third into a rectangle of the cubature's 2 x 2
    // start, y = (j + 1/3) / (2 rows): halving keeps it a third (or two
    // thirds) into every rectangle it straddles, where the rule points see
    // it, until the pilot's error matters (rectangles 1/64 of a row, whose
    // error is then ~1e-5 of the integral). A dyadic place (a quarter) would
    // land on a boundary, then in the blind band: measured 0.99961 for 2
    // seeds of 5.
    // k = 2 u (1 - y) / (2 y - u) inverts y = u / (u + k) (2 + k) / 2.
    const double u = spread->max, halves = 2.0 * rows;
    const double y0 = u / (u + k) * (2 + k) / 2;
    const double y = (std::floor(y0 * halves) + 1.0 / 3.0) / halves;
    if (2 * y > u && y < 1) k = std::clamp(2 * u * (1 - y) / (2 * y - u), 1e-12, 2.0);
    return stats::make_warped_sphere_domain(centre, k);
}

std::unique_ptr<stats::Domain> make_lobe_domain(const stats::SampleBatchFunction& sample, const stats::Vec3& upper_centre,
                                                const stats::Vec3& lower_centre, uint64_t seed) {
    const double k_upper = pilot_lobe_width(sample, upper_centre, true, seed).value_or(1.0);
    const double k_lower = pilot_lobe_width(sample, lower_centre, false, seed).value_or(1.0);
    return stats::make_split_sphere_domain(stats::make_hemisphere_domain(upper_centre, k_upper, true),
                                           stats::make_hemisphere_domain(lower_centre, k_lower, false));
}

}  // namespace wb::checks
