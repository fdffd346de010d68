// Shared by the check tests: one chi2 test of a case at its own resolution.
#pragma once

#include "validation/checks/chi2_case.h"

namespace wb::test {

inline stats::Chi2Result run(const checks::Chi2Case& c, uint64_t samples, uint64_t seed) {
    stats::Chi2Config config;
    config.samples = samples;
    config.res_x = c.res_x;
    config.res_y = c.res_y;
    config.seed = seed;
    return stats::chi2_test(c.sample, c.pdf, *c.domain, config);
}

}  // namespace wb::test
