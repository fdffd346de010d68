// Per-pixel error maps, named as in tev: E (signed error), AE (absolute),
// SE (squared), RAE and RSE (relative to the reference, with relMSE's
// offset, so the mean of RSE is relMSE).
#pragma once

#include "validation/compare/image_pair.h"

#include <array>
#include <string>

namespace wb::compare {

enum class ErrorMetric { E, AE, SE, RAE, RSE };
inline constexpr std::array<ErrorMetric, 5> AllErrorMetrics{ErrorMetric::E, ErrorMetric::AE, ErrorMetric::SE,
                                                            ErrorMetric::RAE, ErrorMetric::RSE};

std::string metric_name(ErrorMetric metric);
bool is_signed(ErrorMetric metric);

// The metric of one value against its reference.
double pixel_error(ErrorMetric metric, double test, double reference);

// The metric per pixel, averaged over R, G, B: a one-channel image ("Y").
Image error_map(const ImagePair& images, ErrorMetric metric);

}  // namespace wb::compare
