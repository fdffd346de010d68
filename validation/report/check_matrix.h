// The checks section of the report: per group (e.g. "bsdf roughdielectric")
// a matrix over its two varying parameters (theta along the columns when it
// varies), each cell coloured by p-value and opening its heatmaps.
#pragma once

#include "validation/report/check_results.h"

#include <string>

namespace wb::report {

std::string check_matrices_html(const CheckResults& checks);

// Cell colour for a p-value: green at p >= 0.1 through yellow to red at
// p <= 1e-6 (log scale).
std::string p_value_color(double p);

}  // namespace wb::report
