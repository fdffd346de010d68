#include "validation/stats/welch.h"

#include "validation/stats/normal.h"
#include "validation/stats/special_functions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wb::stats {

double conservative_welch_dof(double variance_a, double dof_a, double variance_b, double dof_b) {
    double dof = std::numeric_limits<double>::infinity();
    if (variance_a > 0) dof = std::min(dof, dof_a);
    if (variance_b > 0) dof = std::min(dof, dof_b);
    return dof;
}

double t_two_sided(double t, double dof) {
    if (std::isnan(t)) return 0;
    // Beyond 1e7 dof Student's tail equals the normal one to 1e-6 (relative),
    // and erfc keeps the digits of tiny p-values.
    if (std::isinf(dof) || dof > 1e7) return normal_two_sided(t);
    return student_t_two_sided(t, dof);
}

}  // namespace wb::stats
