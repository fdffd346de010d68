// Results of a regress run as JSON: what --json writes and `warpbench
// merge` reads back. Image paths are stored relative to the JSON file, so a
// CI job can move a shard's JSON together with its renders.
#pragma once

#include "validation/regress/runner.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace wb::regress {

struct SuiteResult {
    std::string suite;  // the suite file
    std::vector<CaseResult> cases;

    size_t count(Verdict verdict) const;
};

void write_results_json(const std::string& path, const SuiteResult& results);
// Throws InputError for a missing or malformed file.
SuiteResult read_results_json(const std::string& path);

// Joins shard results: cases in the order of the files given; a case name
// appearing twice is an error.
SuiteResult merge_results(const std::vector<SuiteResult>& shards);

}  // namespace wb::regress
