// Options of the per-pixel z-test (z_test.h) and of the block and image
// mean tests of several renders (scale_tests.h).
#pragma once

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
    // With several test renders: the side of the blocks whose means are
    // Welch-tested (scale_tests.h); 0 turns that scale off. Any 16x16
    // defect holds a whole aligned 8x8 block.
    int defect_block = 8;
};

// The variance of the difference of two means: the sum of theirs, but at
// least the floors of `options` (so that noise-free pixels compare to float
// round-off instead of dividing by zero).
double difference_variance(double x, double reference, double variance_x, double variance_reference,
                           const ZTestOptions& options);

}  // namespace wb::compare
