// The report folder: DIR/index.html (self-contained: style, script and
// plots inline), DIR/data/<case>.js (each case's float images as base64
// Float32 arrays, loaded by <script> so that the page works from file://),
// and DIR/cases/<case>/*.png (tonemapped test and reference, false-colour
// error maps and p-value map).
#pragma once

#include "validation/regress/results_json.h"
#include "validation/report/check_results.h"

#include <string>

namespace wb::report {

// Returns the path of index.html. Cases whose images cannot be read are
// shown without a viewer.
std::string write_html_report(const std::string& directory, const regress::SuiteResult& results,
                              const CheckResults* checks);

std::string base64(const void* data, size_t bytes);

}  // namespace wb::report
