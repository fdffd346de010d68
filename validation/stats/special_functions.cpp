#include "validation/stats/special_functions.h"

#include <unsupported/Eigen/SpecialFunctions>

#include <cmath>
#include <limits>

namespace wb::stats {
namespace {

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of the incomplete beta function, evaluated with Lentz's
// method (Press et al., Numerical Recipes, 3rd ed., section 6.4, eq. 6.4.5:
// d_{2m+1} = -(a+m)(a+b+m)x / ((a+2m)(a+2m+1)), d_{2m} = m(b-m)x / ((a+2m-1)(a+2m))).
double beta_continued_fraction(double x, double a, double b) {
    constexpr double tiny = 1e-300, epsilon = 1e-15;
    constexpr int max_iterations = 10000;
    auto guard = [](double v) { return std::abs(v) < tiny ? tiny : v; };
    double c = 1, d = 1 / guard(1 - (a + b) * x / (a + 1));
    double h = d;
    for (int m = 1; m <= max_iterations; ++m) {
        const double even = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
        d = 1 / guard(1 + even * d);
        c = guard(1 + even / c);
        h *= d * c;
        const double odd = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
        d = 1 / guard(1 + odd * d);
        c = guard(1 + odd / c);
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1) < epsilon) break;
    }
    return h;
}

}  // namespace

double regularized_gamma_q(double a, double x) {
    if (!(a > 0) || !(x >= 0)) return NaN;
    // Eigen's igammac evaluates Q by continued fraction for x > a + 1 and by
    // 1 - series otherwise, the classical split (Numerical Recipes, 6.2).
    return Eigen::numext::igammac(a, x);
}

double chi2_survival(double statistic, double dof) { return regularized_gamma_q(0.5 * dof, 0.5 * statistic); }

double regularized_beta(double x, double a, double b) {
    if (!(a > 0) || !(b > 0) || !(x >= 0 && x <= 1)) return NaN;
    if (x == 0 || x == 1) return x;
    // x^a (1-x)^b / (a B(a, b)) times the continued fraction, which converges
    // fast for x < (a + 1) / (a + b + 2); otherwise use I_x(a,b) = 1 - I_{1-x}(b,a)
    // (Numerical Recipes, eq. 6.4.6).
    const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
    if (x < (a + 1) / (a + b + 2)) return std::exp(log_front) * beta_continued_fraction(x, a, b) / a;
    return 1 - std::exp(log_front) * beta_continued_fraction(1 - x, b, a) / b;
}

double student_t_two_sided(double t, double dof) {
    if (std::isnan(t) || !(dof > 0)) return NaN;
    if (std::isinf(t)) return 0;
    return regularized_beta(dof / (dof + t * t), 0.5 * dof, 0.5);
}

double sidak_significance(double alpha, double tests) {
    if (tests <= 1) return alpha;
    // -expm1(log1p(-alpha) / m) keeps its digits for tiny alpha / m.
    return -std::expm1(std::log1p(-alpha) / tests);
}

}  // namespace wb::stats
