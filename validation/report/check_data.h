// What the report's script knows about the checks: the few fields of each
// matrix cell's record inline in index.html, and each record's histograms
// in DIR/data/checks/<index>.js, loaded only when its cell is opened (so
// that index.html stays small; <script> loads work from file:// where
// fetch() does not).
#pragma once

#include "validation/report/check_results.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace wb::report {

// Writes the histogram scripts and returns {"<index>": record} for the
// records drawn in the matrices: each record as checks::to_json writes it,
// with "histogram" the path of its script or null.
nlohmann::json write_check_data(const std::filesystem::path& report_directory, const CheckResults& checks);

// The script of one record's histograms: it stores them in
// window.WB_CHECK_DATA[index].
std::string histogram_script(size_t index, const nlohmann::json& histogram);

}  // namespace wb::report
