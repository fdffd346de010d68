// What regress and merge do with a set of case results: write the JSON,
// JUnit and HTML outputs asked for, print a summary, pick the exit code.
#pragma once

#include "validation/regress/results_json.h"

#include <string>

namespace wb::cli {

struct ResultOutputs {
    std::string json, junit, report;
    std::string check;  // `warpbench check --json` file to include
};

// Adds --report, --junit, --json, --check to a subcommand.
void add_output_options(CLI::App& command, ResultOutputs& outputs);

// Writes the outputs and returns the exit code: 2 when any case could not
// be judged, 1 when any failed (or a check was unexpected), else 0.
int publish_results(const regress::SuiteResult& results, const ResultOutputs& outputs);

}  // namespace wb::cli
