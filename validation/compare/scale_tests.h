// Welch tests of block means and of the image mean, for a test image that
// is the mean of K independent renders (render_set.h).
//
// The per-pixel test (z_test.h) with K - 1 degrees of freedom stays
// calibrated but, at the Sidak level over thousands of pixel-channels and
// Student's heavy tails, it cannot see a bias of a few per cent: that needs
// many samples per test. A b x b block mean, and the image mean, average
// many pixels; per render k the region's mean m_k is one number, the K
// numbers are independent and identically distributed, so
//   t = (mean_k m_k - ref) / sqrt(var_k(m_k) / K + Var[ref])
// is Welch's statistic, tested against Student's t with min(K - 1, the
// reference's dof) (stats/welch.h). The spread of m_k includes whatever the reconstruction
// filter correlates between pixels; the reference's block variance is
//   Var[ref block] = sum_i Var[ref_i] kappa_i / m^2,  kappa_i = n_eff_i / spp
// (a sample splats into about n_eff / spp pixels with a wide filter, so
// the pixel means of a block are positively correlated; 1 for a box
// filter or when spp is unknown). Each scale is Sidak-corrected over its
// block-channels at alpha / 2, so the two scales together reject a correct
// render with probability at most alpha. docs/validation.md, "Several
// renders", has the measured calibration and power.
#pragma once

#include "validation/compare/image_pair.h"
#include "validation/compare/z_test_options.h"

#include <string>
#include <vector>

namespace wb::compare {

struct ScaleTestResult {
    std::string name;  // "8x8 block means", "image mean"
    int block = 0;     // pixels per block side; 0: the whole image
    size_t tests = 0, rejected = 0;
    double significance = 0, min_p_value = 1;
    // (test - reference) / reference of the region-channel with the smallest p.
    double worst_relative_difference = 0;
    int worst_x = 0, worst_y = 0;  // its top-left pixel
    bool passed = true;
    std::string reason;  // empty when passed
};

// Both scales (the block one only when the image holds more than one
// block); empty when the test has fewer than two renders.
std::vector<ScaleTestResult> scale_tests(const ImagePair& images, const ZTestOptions& options);

}  // namespace wb::compare
