// The order in which a sample takes its variates from the sampler: u_lobe
// (when the routine has a discrete choice) then u, sample after sample.
// The BSDF checks draw in this order, and so do batched callers (the Python
// module), so that a BSDF queried in batches sees exactly the numbers it
// would see one sample at a time.
#pragma once

#include "renderer/core/sampler.h"

#include <cstddef>
#include <vector>

namespace wb::checks {

// The sampler's next per_sample * n numbers, sample after sample.
inline const float* variate_stream(IndependentSampler& sampler, size_t n, size_t per_sample) {
    thread_local std::vector<float> stream;
    stream.resize(per_sample * n);
    sampler.next_1d_n(stream.size(), stream.data());
    return stream.data();
}

// Variates of n samples; u_lobe may be null for routines without one (warps).
inline void draw_variates(IndependentSampler& sampler, size_t n, float* u_lobe, Point2f* u) {
    const size_t per_sample = u_lobe ? 3 : 2;
    const float* v = variate_stream(sampler, n, per_sample);
    for (size_t i = 0; i < n; ++i, v += per_sample) {
        if (u_lobe) u_lobe[i] = v[0];
        u[i] = {v[per_sample - 2], v[per_sample - 1]};
    }
}

// The same numbers as columns: u_lobe (may be null), u_x, u_y.
inline void draw_variates(IndependentSampler& sampler, size_t n, float* u_lobe, float* u_x, float* u_y) {
    const size_t per_sample = u_lobe ? 3 : 2;
    const float* v = variate_stream(sampler, n, per_sample);
    for (size_t i = 0; i < n; ++i, v += per_sample) {
        if (u_lobe) u_lobe[i] = v[0];
        u_x[i] = v[per_sample - 2];
        u_y[i] = v[per_sample - 1];
    }
}

}  // namespace wb::checks
