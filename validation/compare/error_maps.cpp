#include "validation/compare/error_maps.h"

#include "validation/compare/metrics.h"

#include <cmath>

namespace wb::compare {

std::string metric_name(ErrorMetric metric) {
    switch (metric) {
        case ErrorMetric::E: return "E";
        case ErrorMetric::AE: return "AE";
        case ErrorMetric::SE: return "SE";
        case ErrorMetric::RAE: return "RAE";
        case ErrorMetric::RSE: return "RSE";
    }
    return "?";
}

bool is_signed(ErrorMetric metric) { return metric == ErrorMetric::E; }

double pixel_error(ErrorMetric metric, double test, double reference) {
    const double e = test - reference;
    const double relative = e / (reference + RelativeErrorEpsilon);
    switch (metric) {
        case ErrorMetric::E: return e;
        case ErrorMetric::AE: return std::abs(e);
        case ErrorMetric::SE: return e * e;
        case ErrorMetric::RAE: return std::abs(relative);
        case ErrorMetric::RSE: return relative * relative;
    }
    return 0;
}

Image error_map(const ImagePair& images, ErrorMetric metric) {
    Image map(images.width(), images.height(), {"Y"});
    for (int y = 0; y < images.height(); ++y)
        for (int x = 0; x < images.width(); ++x) {
            double sum = 0;
            for (int c = 0; c < 3; ++c) sum += pixel_error(metric, images.test.at(x, y, c), images.reference.at(x, y, c));
            map.at(x, y, 0) = float(sum / 3);
        }
    return map;
}

}  // namespace wb::compare
