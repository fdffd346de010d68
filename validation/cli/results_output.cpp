#include <CLI/CLI.hpp>

#include "validation/cli/command.h"
#include "validation/cli/results_output.h"
#include "validation/report/html_report.h"
#include "validation/report/junit.h"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace wb::cli {

void add_output_options(CLI::App& command, ResultOutputs& outputs) {
    command.add_option("--report", outputs.report, "write the HTML report folder DIR (DIR/index.html)");
    command.add_option("--junit", outputs.junit, "write JUnit XML (one testcase per case and per check)");
    command.add_option("--json", outputs.json, "write the results as JSON (input of `warpbench merge`)");
    command.add_option("--check", outputs.check, "include the results of `warpbench check --json FILE`");
}

int publish_results(const regress::SuiteResult& results, const ResultOutputs& outputs) {
    std::optional<report::CheckResults> checks;
    if (!outputs.check.empty()) checks = report::load_check_results(outputs.check);
    const report::CheckResults* check_results = checks ? &*checks : nullptr;

    if (!outputs.json.empty()) regress::write_results_json(outputs.json, results);
    if (!outputs.junit.empty()) report::write_junit(outputs.junit, results, check_results);
    const size_t passed = results.count(regress::Verdict::Pass), failed = results.count(regress::Verdict::Fail),
                 errors = results.count(regress::Verdict::Error), skipped = results.count(regress::Verdict::Skipped);
    std::printf("%zu cases: %zu passed, %zu failed, %zu could not be judged, %zu skipped\n", results.cases.size(), passed,
                failed, errors, skipped);
    if (checks) std::printf("checks: %zu of %zu as expected\n", checks->records.size() - checks->unexpected(), checks->records.size());
    if (!outputs.report.empty()) {
        const std::string index = report::write_html_report(outputs.report, results, check_results);
        std::printf("report: %s\n", std::filesystem::absolute(index).lexically_normal().string().c_str());
    }
    if (errors > 0) return ExitInputError;
    if (failed > 0 || (checks && checks->unexpected() > 0)) return ExitFailure;
    return ExitOk;
}

}  // namespace wb::cli
