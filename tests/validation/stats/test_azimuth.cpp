#include "validation/stats/azimuth.h"

#include "renderer/core/pcg32.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using wb::stats::wrapped_azimuth;

namespace {

constexpr double TwoPi = 2.0 * std::numbers::pi;

double reference_azimuth(double y, double x) {
    const double phi = std::atan2(y, x);
    return phi < 0.0 ? phi + TwoPi : phi;
}

// Distance on the circle, so 2 pi - 1e-17 and 0 count as equal.
double circular_distance(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, TwoPi - d);
}

TEST(Azimuth, AgreesWithAtan2EverywhereOnTheCircle) {
    wb::PCG32 rng(7, 11);
    double worst = 0.0;
    for (int i = 0; i < 1000000; ++i) {
        const double phi = TwoPi * rng.next_double();
        // Radii from 1e-6 to 1e6 so the ratio y/x covers every octant and scale.
        const double r = std::pow(10.0, 12.0 * rng.next_double() - 6.0);
        const double x = r * std::cos(phi), y = r * std::sin(phi);
        const double a = wrapped_azimuth(y, x);
        ASSERT_GE(a, 0.0);
        ASSERT_LT(a, TwoPi);
        worst = std::max(worst, circular_distance(a, reference_azimuth(y, x)));
    }
    EXPECT_LT(worst, 1e-10);
}

TEST(Azimuth, AxesDiagonalsAndTheOrigin) {
    const double q = std::numbers::pi / 4.0;
    EXPECT_EQ(wrapped_azimuth(0.0, 0.0), 0.0);
    EXPECT_EQ(wrapped_azimuth(0.0, 1.0), 0.0);
    EXPECT_NEAR(wrapped_azimuth(1.0, 0.0), 2 * q, 1e-15);
    EXPECT_NEAR(wrapped_azimuth(0.0, -1.0), 4 * q, 1e-15);
    EXPECT_NEAR(wrapped_azimuth(-1.0, 0.0), 6 * q, 1e-15);
    for (int k = 0; k < 4; ++k) {
        const double phi = (2 * k + 1) * q;
        EXPECT_NEAR(wrapped_azimuth(std::sin(phi), std::cos(phi)), phi, 1e-15) << "diagonal " << k;
    }
    // Just below the +x axis: close to 2 pi, never 2 pi itself.
    const double below = wrapped_azimuth(-1e-300, 1.0);
    EXPECT_LT(below, TwoPi);
    EXPECT_LT(circular_distance(below, 0.0), 1e-15);
}

}  // namespace
