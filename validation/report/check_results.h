// The results of `warpbench check --json FILE`, as the report and the
// JUnit writer read them: {"records": [{name, kind, expected, passed,
// p_value, statistic, dof, samples, seconds, reason [, histogram]}],
// "summary": {...}}. A record may carry its chi2 histograms as
// "histogram": {"res": [w, h], "observed": [...], "expected": [...]}
// (row-major), which the report draws as heatmaps.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wb::report {

struct CheckRecord {
    std::string name, kind, expected, reason;
    bool passed = false;
    std::optional<double> p_value, statistic;
    int dof = 0;
    uint64_t samples = 0;
    double seconds = 0;
    nlohmann::json histogram;  // null when absent

    bool as_expected() const { return passed == (expected != "fail"); }
};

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
