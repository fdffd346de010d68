// Inverse error function, needed to sample Gaussian slopes (Beckmann).
#pragma once

namespace wb {

// erf^{-1}(x) for x in (-1, 1); clamped to ±6 at the ends (erf(6) = 1 in double).
double erf_inverse(double x);
// Giles' polynomial alone: relative error ~1e-7, enough for float results.
double erf_inverse_approx(double x);

}  // namespace wb
