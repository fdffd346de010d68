#include "validation/stats/special_functions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace wb::stats;

TEST(SpecialFunctions, UpperGammaMatchesClosedForms) {
    for (double x : {0.0, 0.1, 1.0, 5.0, 30.0, 200.0}) {
        // Q(1, x) = e^-x and Q(1/2, x) = erfc(sqrt x).
        EXPECT_NEAR(regularized_gamma_q(1.0, x) / std::exp(-x), 1.0, 1e-12) << x;
        if (x < 100) EXPECT_NEAR(regularized_gamma_q(0.5, x) / std::erfc(std::sqrt(x)), 1.0, 1e-10) << x;
        // Q(2, x) = (1 + x) e^-x.
        EXPECT_NEAR(regularized_gamma_q(2.0, x) / ((1 + x) * std::exp(-x)), 1.0, 1e-12) << x;
    }
    EXPECT_TRUE(std::isnan(regularized_gamma_q(-1.0, 1.0)));
}

TEST(SpecialFunctions, ChiSquareSurvivalKnownQuantiles) {
    // Two degrees of freedom: P(X >= s) = exp(-s / 2).
    EXPECT_NEAR(chi2_survival(3.0, 2.0), std::exp(-1.5), 1e-14);
    // Tabulated 0.99 quantiles: 6.634897 (1 dof), 23.209251 (10 dof).
    EXPECT_NEAR(chi2_survival(6.634897, 1.0), 0.01, 1e-7);
    EXPECT_NEAR(chi2_survival(23.209251, 10.0), 0.01, 1e-7);
    // Far tail keeps relative precision (computed directly, not 1 - CDF).
    // Q(5, 300) = e^-300 (1 + 300 + 300^2/2 + 300^3/6 + 300^4/24).
    const double q = std::exp(-300.0) * (1 + 300 + 45000 + 4.5e6 + 3.375e8);
    EXPECT_NEAR(chi2_survival(600.0, 10.0) / q, 1.0, 1e-10);
}

TEST(SpecialFunctions, IncompleteBetaClosedForms) {
    for (double x : {0.0, 0.01, 0.3, 0.5, 0.77, 0.999, 1.0}) {
        EXPECT_NEAR(regularized_beta(x, 1, 1), x, 1e-13);
        EXPECT_NEAR(regularized_beta(x, 3.5, 1), std::pow(x, 3.5), 1e-12);
        EXPECT_NEAR(regularized_beta(x, 1, 4.0), 1 - std::pow(1 - x, 4.0), 1e-12);
        // I_x(a, b) = 1 - I_{1-x}(b, a).
        EXPECT_NEAR(regularized_beta(x, 2.5, 7.0), 1 - regularized_beta(1 - x, 7.0, 2.5), 1e-12);
    }
    EXPECT_NEAR(regularized_beta(0.5, 40.0, 40.0), 0.5, 1e-12);
    // I_x(1/2, 1/2) = (2 / pi) asin(sqrt x).
    EXPECT_NEAR(regularized_beta(0.2, 0.5, 0.5), 2 / std::numbers::pi * std::asin(std::sqrt(0.2)), 1e-12);
}

TEST(SpecialFunctions, StudentTwoSidedTail) {
    for (double t : {0.0, 0.3, 1.0, 4.0, 50.0}) {
        // One dof is Cauchy; two dof have p = 1 - |t| / sqrt(2 + t^2).
        EXPECT_NEAR(student_t_two_sided(t, 1), 1 - 2 / std::numbers::pi * std::atan(t), 1e-12) << t;
        EXPECT_NEAR(student_t_two_sided(-t, 2), 1 - t / std::sqrt(2 + t * t), 1e-12) << t;
    }
    // Tabulated 0.975 quantile for 10 dof.
    EXPECT_NEAR(student_t_two_sided(2.228138852, 10), 0.05, 1e-8);
    // Large dof approaches the normal: P(|Z| >= 1.959964) = 0.05.
    EXPECT_NEAR(student_t_two_sided(1.959964, 1e7), 0.05, 1e-6);
    EXPECT_EQ(student_t_two_sided(INFINITY, 5), 0.0);
}

TEST(SpecialFunctions, SidakKeepsFamilyWiseRate) {
    EXPECT_DOUBLE_EQ(sidak_significance(0.01, 1), 0.01);
    for (double m : {2.0, 37.0, 1e4}) EXPECT_NEAR(std::pow(1 - sidak_significance(0.01, m), m), 0.99, 1e-12);
}
