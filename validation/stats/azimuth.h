// The azimuth of a direction, for binning samples: the chi2 histograms
// locate ~1e6 samples per test, and glibc's double atan2 was a third of the
// time of a cheap warp's test.
#pragma once

namespace wb::stats {

// atan2(y, x) wrapped to [0, 2 pi); 0 for (0, 0). Absolute error below
// 1e-10 rad, far under the ~6e-8 rad resolution of the float directions it
// bins.
double wrapped_azimuth(double y, double x);

}  // namespace wb::stats
