// Tests of two means whose variances are themselves estimated (the
// Behrens-Fisher problem): the difference over the square root of the summed
// variances of the means, t = (a - b) / sqrt(v_a + v_b), against Student's t.
//
// Welch's approximation gives t the Welch-Satterthwaite degrees of freedom
// (Welch 1947, Satterthwaite 1946), nu = (v_a + v_b)^2 / (v_a^2 / nu_a +
// v_b^2 / nu_b), computed from the *estimated* variances. With one side of
// few dof this is liberal: a small estimate v_a both inflates |t| and raises
// nu. Measured (tests/validation/compare/test_render_set.cpp, K = 4 renders
// against a reference of known variance 1/25 of the test's): 2.05 % of
// 30 720 pixel-channels below p = 0.01. We use the conservative choice of Hsu
// (1938) and Scheffe (1970) instead: the smaller dof of the variances that
// contribute. Then t's tail is never heavier than Student's with that many
// dof (adding a known or better-known variance to the denominator only
// lightens it): 0.46 % in the same measurement. A valid level (at most
// the nominal one) matters more in CI than the last factor of power.
#pragma once

namespace wb::stats {

// min(nu_a, nu_b) over the sides with a positive variance; infinity when
// neither has one or both are known exactly (infinite dof).
double conservative_welch_dof(double variance_a, double dof_a, double variance_b, double dof_b);

// Two-sided p-value of t with `dof` degrees of freedom: Student's t tail,
// or the normal tail for infinite dof. NaN maps to 0 (a failure).
double t_two_sided(double t, double dof);

}  // namespace wb::stats
