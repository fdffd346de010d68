// The checks section of the report. Chi2 records (and the bug zoo) are laid
// out per group (e.g. "bsdf roughdielectric") as a matrix over the group's
// parameters -- theta along the columns when it varies, the other
// parameters along the rows -- each cell coloured by p-value and opening
// its observed/expected/difference heatmaps. The far more numerous
// consistency and stability records are counted per group, and only the
// unexpected ones listed.
#pragma once

#include "validation/report/check_results.h"

#include <string>

namespace wb::report {

// Whether a record is drawn as a matrix cell (chi2 or zoo) rather than counted.
bool in_check_matrix(const CheckRecord& record);

std::string check_matrices_html(const CheckResults& checks);
std::string check_counts_html(const CheckResults& checks);

// Cell colour for a p-value: green at p >= 0.1 through yellow to red at
// p <= 1e-6 (log scale).
std::string p_value_color(double p);

}  // namespace wb::report
