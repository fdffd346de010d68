// Summary error metrics of a test image against its reference, over the
// R, G, B channels of every pixel.
#pragma once

#include "validation/compare/image_pair.h"

#include <cstddef>
#include <optional>

namespace wb::compare {

// The offset in relMSE's denominator, as in pbrt-v4's imgtool: it keeps
// black reference pixels from dominating the average.
inline constexpr double RelativeErrorEpsilon = 0.01;

struct ImageMetrics {
    // relMSE = mean of (x - ref)^2 / (ref + 0.01)^2 (pbrt-v4, imgtool).
    double relmse = 0;
    // relMSE of the test image alone, with the reference's own noise taken
    // out: for independent renders E[(x - ref)^2] = E[(x - truth)^2] +
    // Var[ref], so each term subtracts the variance of the reference pixel's
    // mean. Unbiased up to the noise of the denominator; can come out
    // negative when the test is far less noisy than the reference. Only
    // when the reference has variance channels.
    std::optional<double> relmse_without_reference_noise;
    double mse = 0;
    double mae = 0;
    double max_abs_error = 0;
    int max_error_x = 0, max_error_y = 0;
    double mean_luminance_test = 0, mean_luminance_reference = 0;
    // Pixel-channels of the test image that are NaN or infinite; they are
    // left out of the averages above (and fail every check).
    size_t nonfinite = 0;
};

ImageMetrics compute_metrics(const ImagePair& images);

}  // namespace wb::compare
