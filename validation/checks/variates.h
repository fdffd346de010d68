// The order in which a sample takes its variates from the sampler: u_lobe
// (when the routine has a discrete choice) then u, sample after sample.
// The BSDF checks draw in this order, and so do batched callers (the Python
// module), so that a BSDF queried in batches sees exactly the numbers it
// would see one sample at a time.
#pragma once

#include "renderer/core/sampler.h"

#include <cstddef>

namespace wb::checks {

// Variates of n samples; u_lobe may be null for routines without one (warps).
inline void draw_variates(IndependentSampler& sampler, size_t n, float* u_lobe, Point2f* u) {
    for (size_t i = 0; i < n; ++i) {
        if (u_lobe) u_lobe[i] = sampler.next_1d();
        u[i] = sampler.next_2d();
    }
}

}  // namespace wb::checks
