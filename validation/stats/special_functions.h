// Special functions needed by the statistical tests, in double precision.
#pragma once

namespace wb::stats {

// Regularised upper incomplete gamma function Q(a, x) = Gamma(a, x) / Gamma(a),
// computed directly (not as 1 - P) so that tiny p-values keep their digits.
double regularized_gamma_q(double a, double x);

// Upper tail of the chi-square distribution with `dof` degrees of freedom:
// P(X >= statistic) = Q(dof / 2, statistic / 2).
double chi2_survival(double statistic, double dof);

// Regularised incomplete beta function I_x(a, b) = B(x; a, b) / B(a, b).
double regularized_beta(double x, double a, double b);

// Two-sided tail of Student's t distribution with `dof` degrees of freedom:
// P(|T| >= |t|) = I_{dof / (dof + t^2)}(dof / 2, 1 / 2).
double student_t_two_sided(double t, double dof);

// Per-test significance that keeps the family-wise error rate at `alpha`
// over `tests` independent tests (Sidak 1967): 1 - (1 - alpha)^(1 / tests).
double sidak_significance(double alpha, double tests);

}  // namespace wb::stats
