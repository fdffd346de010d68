#include "validation/compare/scale_tests.h"

#include "validation/stats/special_functions.h"
#include "validation/stats/ttest.h"
#include "validation/stats/welch.h"

#include <algorithm>
#include <cmath>

namespace wb::compare {

namespace {

struct Region {
    int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
    double pixels() const { return double(x1 - x0) * double(y1 - y0); }
};

double region_mean(const Image& image, const Region& r, int c) {
    double total = 0;
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) total += image.at(x, y, c);
    return total / r.pixels();
}

// How many pixels one reference sample reaches: n_eff / spp, at least 1.
double correlation_factor(const ImagePair& images, int x, int y) {
    if (!(images.reference_spp > 0)) return 1;
    return std::max(1.0, double(images.reference_samples.at(x, y, 0)) / images.reference_spp);
}

double reference_variance_of_mean(const ImagePair& images, const Region& r, int c) {
    double total = 0;
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) total += images.reference_variance.at(x, y, c) * correlation_factor(images, x, y);
    return total / (r.pixels() * r.pixels());
}

struct RegionTest {
    double p = 1, relative_difference = 0;
};

RegionTest test_region(const ImagePair& images, const Region& region, int c, const ZTestOptions& options) {
    stats::OnlineMoments moments;
    for (const Image& render : images.test_renders) moments.add(region_mean(render, region, c));
    const double mean = moments.mean();
    const double variance_test = moments.variance() / double(moments.count());
    const double reference = region_mean(images.reference, region, c);
    const double variance_reference = reference_variance_of_mean(images, region, c);
    const double variance = difference_variance(mean, reference, variance_test, variance_reference, options);
    const double dof = stats::conservative_welch_dof(variance_test, images.test_dof, variance_reference, images.reference_dof);
    const double t = std::isfinite(mean) ? (mean - reference) / std::sqrt(variance) : NAN;
    return {stats::t_two_sided(t, dof), (mean - reference) / std::max(std::abs(reference), 1e-12)};
}

ScaleTestResult run_scale(const ImagePair& images, int block, const ZTestOptions& options) {
    std::vector<Region> regions;
    if (block == 0) {
        regions.push_back({0, 0, images.width(), images.height()});
    } else {
        for (int y = 0; y < images.height(); y += block)
            for (int x = 0; x < images.width(); x += block)
                regions.push_back({x, y, std::min(x + block, images.width()), std::min(y + block, images.height())});
    }
    ScaleTestResult r;
    r.block = block;
    r.name = block == 0 ? "image mean" : fmt::format("{0}x{0} block means", block);
    r.tests = 3 * regions.size();
    // Half of alpha for each of the two scales (scale_tests.h).
    r.significance = stats::sidak_significance(options.alpha / 2, double(r.tests));
    for (const Region& region : regions)
        for (int c = 0; c < 3; ++c) {
            const RegionTest t = test_region(images, region, c, options);
            if (t.p < r.min_p_value) {
                r.min_p_value = t.p;
                r.worst_relative_difference = t.relative_difference;
                r.worst_x = region.x0;
                r.worst_y = region.y0;
            }
            if (t.p < r.significance) ++r.rejected;
        }
    r.passed = r.rejected == 0;
    if (!r.passed)
        r.reason = fmt::format("{}: {} of {} rejected at p < {:.3g} (smallest p {:.3g}: {:+.2f} % at ({}, {}))", r.name,
                               r.rejected, r.tests, r.significance, r.min_p_value, 100 * r.worst_relative_difference,
                               r.worst_x, r.worst_y);
    return r;
}

}  // namespace

std::vector<ScaleTestResult> scale_tests(const ImagePair& images, const ZTestOptions& options) {
    if (images.test_renders.size() < 2) return {};
    std::vector<ScaleTestResult> results;
    const int block = options.defect_block;
    if (block > 0 && (images.width() > block || images.height() > block)) results.push_back(run_scale(images, block, options));
    results.push_back(run_scale(images, 0, options));
    return results;
}

}  // namespace wb::compare
