#include "validation/cli/bench_command.h"

#include "validation/cli/bench_render_command.h"

#include "validation/checks/bsdf_checks.h"
#include "validation/checks/suite.h"
#include "validation/checks/warp_checks.h"

#include <fmt/format.h>

#include <chrono>

namespace wb::cli {
namespace {

struct BenchOptions {
    bool skip_check = false;
    int repeats = 3;
};

void time_case(const checks::Chi2Case& c, int repeats) {
    stats::Chi2Config config;
    config.res_x = c.res_x;
    config.res_y = c.res_y;
    double best = 1e30, sampling = 0, integration = 0;
    uint64_t evaluations = 0;
    for (int i = 0; i < repeats; ++i) {
        config.seed = uint64_t(i);
        const stats::Chi2Result r = stats::chi2_test(c.sample, c.pdf, *c.domain, config);
        if (r.seconds < best) {
            best = r.seconds;
            sampling = r.sampling_seconds;
            integration = r.integration_seconds;
            evaluations = r.pdf_evaluations;
        }
    }
    fmt::print("  {:<58} {:7.3f} s  (sampling {:.3f}, integration {:.3f}, {} pdf evaluations)\n", c.name, best,
               sampling, integration, evaluations);
}

double time_check(checks::SuiteLevel level) {
    checks::SuiteOptions options;
    options.level = level;
    const auto t0 = std::chrono::steady_clock::now();
    checks::run_suite(options);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run_bench(const BenchOptions& o) {
    fmt::print("seconds per 1M-sample chi2 test (best of {}; target <= 0.25 s for sphere tests on 2 cores)\n", o.repeats);
    using checks::ParamList;
    const std::map<std::string, std::string> none;
    time_case(checks::make_warp_case("uniform_sphere", ParamList(none), 0, 0, 0), o.repeats);
    time_case(checks::make_warp_case("cosine_hemisphere", ParamList(none), 0, 0, 0), o.repeats);
    time_case(checks::make_warp_case("ggx", ParamList(std::map<std::string, std::string>{{"alpha", "0.1"}}), 0, 0, 0), o.repeats);
    time_case(checks::make_warp_case("beckmann", ParamList(std::map<std::string, std::string>{{"alpha", "0.001"}}), 0, 0, 0), o.repeats);
    time_case(checks::make_warp_case("ggx_visible", ParamList(std::map<std::string, std::string>{{"alpha", "0.3"}}), 60, 0, 0), o.repeats);
    const Vector3f wi = checks::incident_direction(60);
    time_case(checks::make_bsdf_case(checks::make_bsdf_setup("diffuse", {}), wi, 0), o.repeats);
    time_case(checks::make_bsdf_case(checks::make_bsdf_setup("microfacet", {}), wi, 0), o.repeats);
    time_case(checks::make_bsdf_case(checks::make_bsdf_setup("roughconductor", {{"alpha", "0.3"}}), wi, 0), o.repeats);
    time_case(checks::make_bsdf_case(checks::make_bsdf_setup("roughdielectric", {{"alpha", "0.3"}}), wi, 0), o.repeats);
    time_case(checks::make_bsdf_case(checks::make_bsdf_setup("roughdielectric", {{"alpha", "0.001"}}), wi, 0), o.repeats);
    if (!o.skip_check) {
        fmt::print("check --quick: {:.1f} s (target <= 15 s)\n", time_check(checks::SuiteLevel::Quick));
        fmt::print("check:         {:.1f} s (target <= 90 s)\n", time_check(checks::SuiteLevel::Default));
    }
    return ExitOk;
}

}  // namespace

Subcommand add_bench_command(CLI::App& app) {
    auto o = std::make_shared<BenchOptions>();
    CLI::App* bench = app.add_subcommand("bench", "benchmarks: bench chi2, bench render");
    bench->require_subcommand(1);
    CLI::App* chi2 = bench->add_subcommand("chi2", "seconds per chi2 test and the wall time of `check`");
    chi2->add_flag("--skip-check", o->skip_check, "do not time `check`");
    chi2->add_option("--repeats", o->repeats, "repetitions per test (the best is printed)")->check(CLI::PositiveNumber);
    const Subcommand render = add_bench_render_command(*bench);
    return {bench, [o, chi2, render] { return chi2->parsed() ? run_bench(*o) : render.run(); }};
}

}  // namespace wb::cli
