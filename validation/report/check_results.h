// The results of `warpbench check --json FILE`, as the report and the
// JUnit writer read them: {"records": [{name, kind, expected, passed,
// p_value, statistic, dof, samples, seconds, reason [, histogram]}],
// "summary": {...}}. A record may carry its chi2 histograms as
// "histogram": {"res": [w, h], "observed": [...], "expected": [...]}
// (row-major), which the report draws as heatmaps.
#pragma once

#include "validation/checks/record.h"

#include <map>
#include <string>
#include <vector>

namespace wb::report {

// The records `warpbench check` wrote, read back with the same serializer.
using CheckRecord = checks::CheckRecord;

struct CheckResults {
    std::string file;
    std::vector<CheckRecord> records;
    size_t unexpected() const;
};

// Throws InputError for an unreadable or malformed file.
CheckResults load_check_results(const std::string& path);

// Names like "bsdf roughdielectric alpha=0.1 int_ior=1.5 theta=30": the
// words before the first key=value are the group, the rest its parameters.
struct CheckName {
    std::string group;
    std::map<std::string, std::string> parameters;
};
CheckName parse_check_name(const std::string& name);

}  // namespace wb::report
