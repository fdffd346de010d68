// Shared by the scene tests: rendering a shipped scene, and the per-pixel
// statistical comparison of two renders (or of a render with exact values).
//
// The comparison is a two-sample z-test per pixel and channel,
//   z = (a - b) / sqrt(var_a + var_b),
// with the variances of the pixel means that the film records, and Sidak's
// correction for the number of tests: the images agree at level alpha when
// every p-value exceeds 1 - (1 - alpha)^(1/N) (alpha = DefaultAlpha). With 64 or more samples per
// pixel the normal approximation of the t statistic is close enough.
#pragma once

#include "renderer/image/exr.h"
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"
#include "validation/stats/special_functions.h"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <string>

namespace wb::testing {

inline std::string scene_path(const std::string& relative) {
    return std::string(WARPBENCH_SOURCE_DIR) + "/scenes/" + relative;
}

struct SceneRender {
    Image image;  // R, G, B, variance.R/G/B, n_eff
    uint64_t invalid_samples = 0;
};

inline SceneRender render_scene(const std::string& relative, const std::string& integrator, uint32_t spp,
                                uint64_t seed = 1, const SceneDefines& defines = {}) {
    const auto scene = load_scene(scene_path(relative), defines, integrator);
    RenderOptions options;
    options.spp = spp;
    options.seed = seed;
    const RenderResult result = render(*scene, options);
    return {result.image, result.invalid_samples};
}

struct Comparison {
    double min_p = 1.0;
    size_t tests = 0;
    double threshold = 0.0;  // Sidak-corrected per-test level
    std::string worst;       // where min_p was found

    bool agree() const { return min_p > threshold; }
    std::string describe() const {
        return fmt::format("min p-value {:.3g} at {} over {} tests (threshold {:.3g})", min_p, worst, tests, threshold);
    }
};

// Per comparison. The suite makes a few dozen comparisons, so a correct
// renderer fails one of them by chance with probability of a few percent.
inline constexpr double DefaultAlpha = 1e-3;

// p-value of a difference with the given variance (exact values: variance 0).
inline double two_sided_p(double difference, double variance) {
    if (variance <= 0.0) return difference == 0.0 ? 1.0 : 0.0;
    return std::erfc(std::abs(difference) / std::sqrt(2.0 * variance));
}

// `expected(x, y, c)` gives the reference value and its variance.
using Reference = std::function<std::pair<double, double>(int x, int y, int c)>;

inline Comparison compare(const Image& image, const Reference& reference, double alpha = DefaultAlpha) {
    Comparison result;
    const int var = *image.channel_index(VarianceChannels[0]);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                const auto [value, variance] = reference(x, y, c);
                const double p = two_sided_p(image.at(x, y, c) - value, image.at(x, y, var + c) + variance);
                ++result.tests;
                if (p < result.min_p) {
                    result.min_p = p;
                    result.worst = fmt::format("pixel ({}, {}) channel {}: {} vs {}", x, y, c, image.at(x, y, c), value);
                }
            }
    result.threshold = stats::sidak_significance(alpha, static_cast<double>(result.tests));
    return result;
}

// Two renders, or a render and a reference EXR, both with variance channels.
inline Comparison compare(const Image& a, const Image& b, double alpha = DefaultAlpha) {
    const int var = *b.channel_index(VarianceChannels[0]);
    return compare(a, [&](int x, int y, int c) {
        return std::pair<double, double>(b.at(x, y, c), b.at(x, y, var + c));
    }, alpha);
}

}  // namespace wb::testing
