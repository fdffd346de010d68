// The standard normal distribution's tails, for z-tests.
#pragma once

namespace wb::stats {

// Two-sided tail P(|Z| >= |z|) of a standard normal Z: erfc(|z| / sqrt(2)).
// Computed with erfc rather than 1 - erf so that tiny p-values keep their
// digits; NaN maps to 0 (a NaN statistic is a failure, never a pass).
double normal_two_sided(double z);

}  // namespace wb::stats
