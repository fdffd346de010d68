// One comparison of a test image against its reference: metrics, the
// two-sample z-test, and the images that explain a verdict.
#pragma once

#include "validation/compare/metrics.h"
#include "validation/compare/z_test.h"

#include <string>
#include <vector>

namespace wb::compare {

struct Comparison {
    ImageMetrics metrics;
    ZTestResult z_test;
};

Comparison compare(const ImagePair& images, const ZTestOptions& options = {});

// Per pixel, how strongly the z-test rejects: -log10 of the smallest p-value
// over R, G, B divided by -log10 of the corrected significance, so that
// values >= 1 are rejected pixels (one channel, "Y").
Image rejection_map(const ZTestResult& z_test);

// PNG files written into `directory` (paths relative to it).
struct ComparisonImages {
    std::string test, reference;  // tonemapped (sRGB, exposure 0)
    std::string p_values;         // rejection_map in false colour
    std::vector<std::pair<std::string, std::string>> error_maps;  // (metric name, file) for E..RSE
};

ComparisonImages write_comparison_images(const std::string& directory, const ImagePair& images,
                                         const Comparison& comparison);

}  // namespace wb::compare
