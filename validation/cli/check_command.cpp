// warpbench check [--seed K] [--quick|--full] [--json FILE] [--junit FILE] [--scenes DIR]
#include "validation/cli/check_command.h"

#include "renderer/image/atomic_file.h"
#include "validation/checks/suite.h"
#include "validation/report/junit.h"

#include <fmt/format.h>

namespace wb::cli {
namespace {

struct CheckOptions {
    uint64_t seed = 1;
    bool quick = false, full = false, verbose = false;
    std::string json, junit, scenes;
};

int run_check(const CheckOptions& o) {
    checks::SuiteOptions options;
    options.seed = o.seed;
    options.scenes_dir = o.scenes;
    options.level = o.quick ? checks::SuiteLevel::Quick : o.full ? checks::SuiteLevel::Full : checks::SuiteLevel::Default;
    options.on_record = [&](const checks::CheckRecord& r) {
        if (r.as_expected() && !o.verbose) return;
        fmt::print("{} {:<12} {}{}\n", r.as_expected() ? "ok  " : "FAIL", r.kind, r.name,
                   r.reason.empty() ? "" : "\n       " + r.reason);
    };
    const checks::SuiteResult result = checks::run_suite(options);
    int zoo = 0, zoo_caught = 0;
    for (const auto& r : result.records)
        if (r.expected == "fail") {
            ++zoo;
            zoo_caught += !r.passed;
        }
    const auto& s = result.summary;
    fmt::print("{} tests, {} as expected, {} unexpected; zoo {}/{} caught; per-test significance {:.3g}; {:.1f} s\n",
               s.total, s.total - s.unexpected, s.unexpected, zoo_caught, zoo, s.per_test_significance, s.seconds);
    if (!o.json.empty()) write_text_file(o.json, checks::to_json(result.records, s).dump(1) + "\n");
    if (!o.junit.empty()) {
        const report::CheckResults checks{o.junit, result.records};
        report::write_junit(o.junit, {}, &checks);
    }
    return s.ok() ? ExitOk : ExitFailure;
}

}  // namespace

Subcommand add_check_command(CLI::App& app) {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand("check", "run the whole validation suite (warps, BSDFs, emitters, MIS weights, bug zoo)");
    sub->add_option("--seed", o->seed, "random seed");
    auto* quick = sub->add_flag("--quick", o->quick, "fewer samples and configurations (what ctest runs)");
    sub->add_flag("--full", o->full, "the full sample counts (100 000 per stability configuration)")->excludes(quick);
    sub->add_flag("--verbose", o->verbose, "print every record, not only the unexpected ones");
    sub->add_option("--json", o->json, "write every record and a summary as JSON");
    sub->add_option("--junit", o->junit, "write a JUnit XML report");
    sub->add_option("--scenes", o->scenes, "scenes directory of the light-choice check (veach/veach.xml); default: the source tree's");

    return {sub, [o] { return run_check(*o); }};
}

}  // namespace wb::cli
