#include "validation/stats/arc_cosine.h"

#include "renderer/core/pcg32.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using wb::stats::arc_cosine;

namespace {

TEST(ArcCosine, AgreesWithAcosOnTheWholeInterval) {
    wb::PCG32 rng(5, 3);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        // Uniform in c, and clustered at both ends where the angle is small.
        const double t = rng.next_double();
        const double c = i % 2 ? 2.0 * t - 1.0 : std::copysign(1.0 - std::pow(10.0, -12.0 * t), t - 0.5);
        worst = std::max(worst, std::abs(arc_cosine(c) - std::acos(c)));
    }
    EXPECT_LT(worst, 2e-10);
}

TEST(ArcCosine, EndsAndMiddle) {
    EXPECT_EQ(arc_cosine(1.0), 0.0);
    EXPECT_NEAR(arc_cosine(-1.0), std::numbers::pi, 1e-15);
    EXPECT_NEAR(arc_cosine(0.0), std::numbers::pi / 2.0, 1e-15);
    // Small angles keep their relative precision: acos(cos 1e-6) = 1e-6.
    EXPECT_NEAR(arc_cosine(std::cos(1e-6)) / 1e-6, 1.0, 1e-4);
}

}  // namespace
