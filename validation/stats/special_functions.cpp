#include "validation/stats/special_functions.h"

#include <unsupported/Eigen/SpecialFunctions>

#include <cmath>
#include <limits>

namespace wb::stats {

double regularized_gamma_q(double a, double x) {
    if (!(a > 0) || !(x >= 0)) return std::numeric_limits<double>::quiet_NaN();
    // Eigen's igammac evaluates Q by continued fraction for x > a + 1 and by
    // 1 - series otherwise, the classical split (Numerical Recipes, 6.2).
    return Eigen::numext::igammac(a, x);
}

double chi2_survival(double statistic, double dof) { return regularized_gamma_q(0.5 * dof, 0.5 * statistic); }

}  // namespace wb::stats
