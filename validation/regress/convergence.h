// Speed against error: relMSE as a function of render time.
//
// A progressive case renders a ladder of independent images with 1, 2,
// 4, ... samples per pixel (or 1/16, 1/8, ... of its time budget) up to its
// budget, and logs (seconds, spp, relMSE) of each against the reference.
// Monte Carlo error falls as 1/time, so efficiency = 1 / (relMSE * seconds)
// is roughly constant along the ladder and compares integrators fairly.
#pragma once

#include "validation/regress/suite.h"

#include <vector>

namespace wb::regress {

struct ConvergencePoint {
    double seconds = 0;
    uint32_t spp = 0;
    double relmse = 0;
};

// The budgets of the ladder, smallest first, ending with `budget` itself.
std::vector<Budget> progressive_ladder(const Budget& budget);

// 1 / (relMSE * seconds); 0 when either is 0 or not finite.
double efficiency(double relmse, double seconds);

// relMSE at time t, interpolated linearly in log-log between logged points;
// beyond them extrapolated along relMSE ~ 1/t from the nearest point.
double relmse_at(const std::vector<ConvergencePoint>& log, double seconds);

}  // namespace wb::regress
