// Inverse error function, needed to sample Gaussian slopes (Beckmann).
#pragma once

namespace wb {

// erf^{-1}(x) for x in (-1, 1); clamped to ±6 at the ends (erf(6) = 1 in double).
double erf_inverse(double x);

}  // namespace wb
