#include "validation/stats/welch.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wb::stats {
namespace {

TEST(Welch, ConservativeDofIsTheSmallerOfTheContributingSides) {
    EXPECT_EQ(conservative_welch_dof(0.2, 7, 0.1, 15), 7.0);
    EXPECT_EQ(conservative_welch_dof(0.2, 7, 0.1, INFINITY), 7.0) << "a known reference variance";
    EXPECT_EQ(conservative_welch_dof(0, 7, 0.1, 15), 15.0) << "a side without variance contributes no dof";
    EXPECT_TRUE(std::isinf(conservative_welch_dof(0.3, INFINITY, 0.1, INFINITY)));
    EXPECT_TRUE(std::isinf(conservative_welch_dof(0, 3, 0, 3)));
}

TEST(Welch, TailIsStudentsWithFiniteDofAndNormalOtherwise) {
    // Student's t quantiles (two-sided 5 % and 1 %, tables): 3 dof 3.182446,
    // 5.840909; 7 dof 2.364624, 3.499483; 15 dof 2.131450.
    EXPECT_NEAR(t_two_sided(3.182446305, 3), 0.05, 1e-8);
    EXPECT_NEAR(t_two_sided(5.840909309, 3), 0.01, 1e-8);
    EXPECT_NEAR(t_two_sided(-2.364624252, 7), 0.05, 1e-8);
    EXPECT_NEAR(t_two_sided(3.499483297, 7), 0.01, 1e-8);
    EXPECT_NEAR(t_two_sided(2.131449546, 15), 0.05, 1e-8);
    EXPECT_NEAR(t_two_sided(1.959963985, INFINITY), 0.05, 1e-9);
    // Few dof have much heavier tails: |t| = 5 is p = 5.7e-7 for a normal
    // and 0.015 with 3 dof.
    EXPECT_LT(t_two_sided(5, INFINITY), 1e-6);
    EXPECT_NEAR(t_two_sided(5, 3), 0.01539, 1e-4);
    EXPECT_EQ(t_two_sided(NAN, 3), 0.0);
}

}  // namespace
}  // namespace wb::stats
