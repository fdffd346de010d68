// The per-pixel two-sample z-test of a render against its reference.
//
// Each pixel-channel's mean x has an estimated variance var_x of that mean
// (the render's variance.R/G/B channels hold var/n already), and so has the
// reference's; with sample counts (n_eff) each image's per-sample variance
// is at least the other's, see z_test.cpp. Under the hypothesis that both estimate the same value,
//   z = (x - ref) / sqrt(var_x / n_x + var_ref / n_ref)
// is approximately standard normal; its two-sided p-value is tested at the
// Sidak-corrected significance (Sidak 1967) that keeps the family-wise
// error over all pixel-channels at alpha. As in Mitsuba 3's render tests
// (which use the reference variance only; we use both), the image passes
// when at least 99.75 % of its pixel-channels pass -- a few pixels where the
// variance estimate itself is poor (rare paths not yet sampled) must not
// fail a render -- and none is NaN or infinite.
#pragma once

#include "renderer/image/image.h"
#include "validation/compare/image_pair.h"

#include <string>

namespace wb::compare {

struct ZTestOptions {
    double alpha = 0.01;
    double required_pass_fraction = 0.9975;
    // The variance of the difference is at least
    //   absolute_variance_floor + (relative_noise_floor * max(|x|, |ref|))^2,
    // so that noise-free pixels (flat regions of a deterministic
    // integrator) compare to float round-off instead of dividing by zero.
    double absolute_variance_floor = 1e-10;
    double relative_noise_floor = 1e-4;
    // Compare the means of block_size x block_size pixel blocks instead of
    // single pixels (1: per pixel). For estimators whose pixel values rest on
    // a handful of rare samples (BSDF sampling of a small light), neither the
    // pixel mean is near normal nor its variance estimate usable -- a pixel
    // whose samples all missed reports 0 +- 0. The mean of a block holds
    // block_size^2 times as many samples, so the central limit theorem
    // applies again; see docs/validation.md, "Heavy-tailed pixels". Blocks
    // of at most 8 still locate a 16x16 defect.
    int block_size = 1;
    // Each pixel's per-sample variance is taken as at least the mean over the
    // (2 r + 1)^2 pixels around it (of the same image, at the block level;
    // pixels without a sample count take no part); 0 turns it off. It keeps a
    // low-spp render whose pixels missed a rare light from being judged by
    // its 0 +- 0 (docs/validation.md, "Low spp against another estimator").
    int neighbourhood_radius = 2;
};

struct ZTestResult {
    size_t pixel_channels = 0;
    size_t rejected = 0;   // p-value below the corrected significance
    size_t nonfinite = 0;  // NaN or Inf in the test image (counted as rejected)
    double significance = 0;  // the Sidak-corrected per-pixel-channel level
    double pass_fraction = 1;
    double min_p_value = 1;
    bool passed = true;
    std::string reason;  // empty when passed
    // Per pixel and channel (R, G, B): the p-value, and z itself (with
    // blocks, every pixel shows its block's).
    Image p_values, z;
};

ZTestResult z_test(const ImagePair& images, const ZTestOptions& options = {});

}  // namespace wb::compare
