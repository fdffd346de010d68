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

// The variates of n samples as columns: u_lobe (may be null), u_x, u_y.
inline void draw_variates(IndependentSampler& sampler, size_t n, float* u_lobe, float* u_x, float* u_y) {
    float* with_lobe[] = {u_lobe, u_x, u_y};
    sampler.next_1d_columns(n, u_lobe ? 3 : 2, u_lobe ? with_lobe : with_lobe + 1);
}

// The same numbers with u as points; u_lobe may be null for routines
// without one (warps).
inline void draw_variates(IndependentSampler& sampler, size_t n, float* u_lobe, Point2f* u) {
    thread_local std::vector<float> u_x, u_y;
    u_x.resize(n);
    u_y.resize(n);
    draw_variates(sampler, n, u_lobe, u_x.data(), u_y.data());
    for (size_t i = 0; i < n; ++i) u[i] = {u_x[i], u_y[i]};
}

}  // namespace wb::checks
