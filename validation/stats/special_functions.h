// Special functions needed by the statistical tests, in double precision.
#pragma once

namespace wb::stats {

// Regularised upper incomplete gamma function Q(a, x) = Gamma(a, x) / Gamma(a),
// computed directly (not as 1 - P) so that tiny p-values keep their digits.
double regularized_gamma_q(double a, double x);

// Upper tail of the chi-square distribution with `dof` degrees of freedom:
// P(X >= statistic) = Q(dof / 2, statistic / 2).
double chi2_survival(double statistic, double dof);

}  // namespace wb::stats
