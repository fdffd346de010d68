#include "validation/stats/normal.h"

#include <cmath>

namespace wb::stats {

double normal_two_sided(double z) {
    if (std::isnan(z)) return 0.0;
    return std::erfc(std::abs(z) / std::sqrt(2.0));
}

}  // namespace wb::stats
