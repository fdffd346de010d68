#include "validation/compare/metrics.h"

#include <cmath>

namespace wb::compare {

ImageMetrics compute_metrics(const ImagePair& images) {
    ImageMetrics m;
    double sum_relative_squared = 0, sum_reference_noise = 0, sum_squared = 0, sum_absolute = 0;
    double luminance_test = 0, luminance_reference = 0;
    size_t finite = 0;
    for (int y = 0; y < images.height(); ++y)
        for (int x = 0; x < images.width(); ++x) {
            const Color3f test = images.test.color(x, y), reference = images.reference.color(x, y);
            const Color3f reference_variance =
                images.has_reference_variance ? images.reference_variance.color(x, y) : Color3f::Zero();
            if (test.allFinite()) luminance_test += luminance(test);
            luminance_reference += luminance(reference);
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(test[c])) {
                    ++m.nonfinite;
                    continue;
                }
                const double difference = double(test[c]) - double(reference[c]);
                const double denominator = double(reference[c]) + RelativeErrorEpsilon;
                sum_relative_squared += difference * difference / (denominator * denominator);
                sum_reference_noise += reference_variance[c] / (denominator * denominator);
                sum_squared += difference * difference;
                sum_absolute += std::abs(difference);
                ++finite;
                if (std::abs(difference) > m.max_abs_error) {
                    m.max_abs_error = std::abs(difference);
                    m.max_error_x = x;
                    m.max_error_y = y;
                }
            }
        }
    const double count = finite > 0 ? double(finite) : 1.0;
    m.relmse = sum_relative_squared / count;
    if (images.has_reference_variance) m.relmse_without_reference_noise = (sum_relative_squared - sum_reference_noise) / count;
    m.mse = sum_squared / count;
    m.mae = sum_absolute / count;
    const double pixels = images.pixel_count() > 0 ? double(images.pixel_count()) : 1.0;
    m.mean_luminance_test = luminance_test / pixels;
    m.mean_luminance_reference = luminance_reference / pixels;
    return m;
}

}  // namespace wb::compare
