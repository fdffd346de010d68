// The azimuth of a direction, for binning samples: the chi2 histograms
// locate ~1e6 samples per test, and glibc's double atan2 was a third of the
// time of a cheap warp's test.
//
// Written once over the lane type D (double, or a batch of doubles:
// renderer/core/simd.h); only +, -, *, / and comparisons, so every width
// gives the same bits.
#pragma once

#include "renderer/core/simd.h"

#include <numbers>

namespace wb::stats {

// The series of atan t for |t| <= tan(pi/8) = 0.414: the alternating
// series atan t = sum_k (-1)^k t^(2k+1) / (2k+1) stopped after k = 10 errs by
// less than its next term, 0.414^23 / 23 < 1e-10.
template <class D>
D atan_series(const D& t) {
    const D t2 = t * t;
    D series(1.0 / 21.0);
    for (int k = 9; k >= 0; --k) series = D((k % 2 == 0 ? 1.0 : -1.0) / (2 * k + 1)) + t2 * series;
    return t * series;
}

// atan(s / l) for 0 <= s <= l, l > 0, with one division. Above tan(pi/8),
// atan(s / l) = pi/4 + atan((s - l) / (s + l)) brings the argument into the
// series' range (the difference of the sides, not of their ratio and 1).
template <class D>
D atan_of_ratio(const D& s, const D& l) {
    const auto reduce = s > D(0.41421356237309503) * l;
    const D t = simd::select(reduce, s - l, s) / simd::select(reduce, s + l, l);
    return simd::select(reduce, D(std::numbers::pi / 4.0), D(0.0)) + atan_series(t);
}

// atan2(y, x) wrapped to [0, 2 pi); 0 for (0, 0). Absolute error below
// 1e-10 rad, far under the ~6e-8 rad resolution of the float directions it
// bins.
template <class D>
D wrapped_azimuth(const D& y, const D& x) {
    const D ax = simd::abs(x), ay = simd::abs(y);
    const auto steep = ay > ax;
    // The first octant, then its reflections into the other seven. The
    // larger side is 0 only at (0, 0).
    const D larger = simd::select(steep, ay, ax), smaller = simd::select(steep, ax, ay);
    const D base = atan_of_ratio(smaller, simd::select(larger > D(0.0), larger, D(1.0)));
    D a = simd::select(steep, D(std::numbers::pi / 2.0) - base, base);
    a = simd::select(x < D(0.0), D(std::numbers::pi) - a, a);
    a = simd::select(y < D(0.0), D(2.0 * std::numbers::pi) - a, a);
    a = simd::select(a < D(2.0 * std::numbers::pi), a, D(0.0));
    return simd::select(ax == D(0.0) && ay == D(0.0), D(0.0), a);
}

inline double wrapped_azimuth(double y, double x) { return wrapped_azimuth<double>(y, x); }

}  // namespace wb::stats
