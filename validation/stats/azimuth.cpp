#include "validation/stats/azimuth.h"

#include <cmath>
#include <numbers>

namespace wb::stats {
namespace {

// atan t for 0 <= t <= 1. Above tan(pi/8), atan t = pi/4 + atan((t - 1) / (t + 1))
// brings the argument to |t| <= tan(pi/8) = 0.414, where the alternating series
// atan t = sum_k (-1)^k t^(2k+1) / (2k+1) stopped after k = 10 errs by less than
// its next term, 0.414^23 / 23 < 1e-10.
double atan_unit(double t) {
    double offset = 0.0;
    if (t > 0.41421356237309503) {
        t = (t - 1.0) / (t + 1.0);
        offset = std::numbers::pi / 4.0;
    }
    const double t2 = t * t;
    double series = 1.0 / 21.0;
    for (int k = 9; k >= 0; --k) series = (k % 2 == 0 ? 1.0 : -1.0) / (2 * k + 1) + t2 * series;
    return offset + t * series;
}

}  // namespace

double wrapped_azimuth(double y, double x) {
    const double ax = std::abs(x), ay = std::abs(y);
    if (ax == 0.0 && ay == 0.0) return 0.0;
    // The first octant, then its reflections into the other seven.
    double a = ay > ax ? std::numbers::pi / 2.0 - atan_unit(ax / ay) : atan_unit(ay / ax);
    if (x < 0.0) a = std::numbers::pi - a;
    if (y < 0.0) a = 2.0 * std::numbers::pi - a;
    return a < 2.0 * std::numbers::pi ? a : 0.0;
}

}  // namespace wb::stats
