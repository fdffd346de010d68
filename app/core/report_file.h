// Regression results the compare view opens: the JSON `warpbench regress
// --json FILE` writes (read by the validation library, image paths resolved
// against the file), given as the file itself or as a folder holding it
// (e.g. the --report folder when --json was written into it).
#pragma once

#include "validation/regress/results_json.h"

#include <string>

namespace wb::gui {

struct OpenedReport {
    std::string json;  // the results file actually read
    regress::SuiteResult results;
};

// Throws wb::InputError when no results JSON is found or it cannot be read.
OpenedReport open_report(const std::string& file_or_directory);

// The case called `name`; InputError listing the cases when there is none.
const regress::CaseResult& find_case(const OpenedReport& report, const std::string& name);

}  // namespace wb::gui
