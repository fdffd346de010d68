// acos for binning samples by their polar angle (the lat-long chart's
// v = theta / pi), written once over the lane type D (double, or a batch of
// doubles: renderer/core/simd.h) from wrapped_azimuth's atan, so that every
// width gives the same bits; glibc's acos lane by lane was a tenth of an
// environment map's chi2 test.
#pragma once

#include "validation/stats/azimuth.h"

namespace wb::stats {

// theta = acos(c) for c in [-1, 1], by the half angle: tan(theta / 2) =
// sin theta / (1 + cos theta) = sqrt(1 - c) / sqrt(1 + c), theta / 2 in
// [0, pi / 2], so theta = 2 atan2(sqrt(1 - c), sqrt(1 + c)). Near c = +-1
// the side that vanishes, 1 - c or 1 + c, is exact (Sterbenz), so the small
// angles keep their relative precision; the absolute error is twice
// wrapped_azimuth's, below 2e-10 rad.
template <class D>
D arc_cosine(const D& c) {
    return D(2.0) * wrapped_azimuth(simd::sqrt(D(1.0) - c), simd::sqrt(D(1.0) + c));
}

}  // namespace wb::stats
