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

// Variates of n samples; u_lobe may be null for routines without one (warps).
inline void draw_variates(IndependentSampler& sampler, size_t n, float* u_lobe, Point2f* u) {
    const size_t per_sample = u_lobe ? 3 : 2;
    thread_local std::vector<float> stream;
    stream.resize(per_sample * n);
    sampler.next_1d_n(stream.size(), stream.data());
    for (size_t i = 0; i < n; ++i) {
        const float* v = stream.data() + per_sample * i;
        if (u_lobe) u_lobe[i] = *v++;
        u[i] = {v[0], v[1]};
    }
}

}  // namespace wb::checks
