#include "validation/compare/z_test.h"

#include "validation/stats/normal.h"
#include "validation/stats/special_functions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wb::compare {

namespace {

// A variance of the mean estimated from a handful of samples is itself very
// noisy: 8 samples of an edge pixel may all land on one side and report
// zero. When both images know their sample counts, each image's per-sample
// variance is taken as at least the other's (usually the same integrator,
// so the far better estimate from the longer render applies; for different
// integrators this can only make the test more conservative).
void share_sample_variance(double& variance_x, double n_x, double& variance_reference, double n_reference) {
    if (!(n_x > 0 && n_reference > 0)) return;
    const double per_sample = std::max(variance_x * n_x, variance_reference * n_reference);
    variance_x = std::max(variance_x, per_sample / n_x);
    variance_reference = std::max(variance_reference, per_sample / n_reference);
}

double difference_variance(double x, double reference, double variance_x, double variance_reference,
                           const ZTestOptions& options) {
    const double noise_floor = options.relative_noise_floor * std::max(std::abs(x), std::abs(reference));
    return std::max(variance_x + variance_reference, options.absolute_variance_floor + noise_floor * noise_floor);
}

std::string failure_reason(const ZTestResult& r, const ZTestOptions& options) {
    if (r.nonfinite > 0) return fmt::format("{} pixel-channels are NaN or infinite", r.nonfinite);
    return fmt::format("only {:.3f} % of pixel-channels pass (need {:.2f} %): {} rejected at p < {:.3g}",
                       100 * r.pass_fraction, 100 * options.required_pass_fraction, r.rejected, r.significance);
}

}  // namespace

ZTestResult z_test(const ImagePair& images, const ZTestOptions& options) {
    ZTestResult r;
    r.pixel_channels = 3 * images.pixel_count();
    r.significance = stats::sidak_significance(options.alpha, double(r.pixel_channels));
    r.p_values = Image(images.width(), images.height(), RgbChannels);
    r.z = Image(images.width(), images.height(), RgbChannels);
    for (int y = 0; y < images.height(); ++y)
        for (int x = 0; x < images.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                const double test = images.test.at(x, y, c), reference = images.reference.at(x, y, c);
                double z = std::numeric_limits<double>::quiet_NaN();
                if (std::isfinite(test)) {
                    double variance_test = images.test_variance.at(x, y, c);
                    double variance_reference = images.reference_variance.at(x, y, c);
                    share_sample_variance(variance_test, images.test_samples.at(x, y, 0), variance_reference,
                                          images.reference_samples.at(x, y, 0));
                    const double variance =
                        difference_variance(test, reference, variance_test, variance_reference, options);
                    z = (test - reference) / std::sqrt(variance);
                } else {
                    ++r.nonfinite;
                }
                const double p = stats::normal_two_sided(z);
                r.p_values.at(x, y, c) = float(p);
                r.z.at(x, y, c) = float(z);
                r.min_p_value = std::min(r.min_p_value, p);
                if (p < r.significance) ++r.rejected;
            }
    r.pass_fraction = r.pixel_channels > 0 ? 1.0 - double(r.rejected) / double(r.pixel_channels) : 1.0;
    r.passed = r.nonfinite == 0 && r.pass_fraction >= options.required_pass_fraction;
    if (!r.passed) r.reason = failure_reason(r, options);
    return r;
}

}  // namespace wb::compare
