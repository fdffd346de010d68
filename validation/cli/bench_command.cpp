#include "validation/cli/bench_command.h"

#include "validation/cli/bench_render_command.h"
#include "validation/cli/bench_mitsuba_chi2.h"
#include "validation/cli/bench_python.h"

#include "validation/checks/bsdf_checks.h"
#include "validation/checks/chi2_request.h"
#include "validation/checks/suite.h"
#include "validation/checks/warp_checks.h"
#include "validation/cli/load_average.h"
#include "validation/cli/peak_rss.h"
#include "validation/cli/plugin_option.h"
#include "renderer/core/log.h"
#include "renderer/warps/plugin_warp.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/resource.h>

#include <chrono>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

namespace wb::cli {
namespace {

struct BenchOptions {
    bool skip_check = false;
    int repeats = 3;
    std::vector<std::string> plugins;
    // "PLUGIN_OBJECT k=v ... vs BUILTIN k=v ...": timed side by side.
    std::vector<std::string> pairs;
    bool no_mitsuba = false;
    MitsubaChi2Options mitsuba;
    bool emitters_only = false;
    // The emitter rows with the 2D cubature alone (as before the
    // edge-resolving rule), for comparison.
    bool cubature_only = false;
};

// Wall and CPU (user + system, all threads) seconds of a piece of work: on a
// shared machine the CPU time shows what the wall time would be when idle.
struct Timing {
    double wall = 0, cpu = 0;
};

double process_cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return seconds(u.ru_utime) + seconds(u.ru_stime);
}

template <typename F>
Timing timed(F&& work) {
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = process_cpu_seconds();
    work();
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), process_cpu_seconds() - cpu0};
}

struct TimedCase {
    Timing best;
    stats::Chi2Result fastest;
};

// One run of the case's test with `seed`.
Timing time_run(const checks::Chi2Case& c, uint64_t seed, stats::Chi2Result* result = nullptr) {
    stats::Chi2Config config = checks::chi2_config(c);
    config.seed = seed;
    stats::Chi2Result r;
    const Timing t = timed([&] { r = stats::chi2_test(c.sample, c.pdf, *c.domain, config); });
    if (result) *result = std::move(r);
    return t;
}

// The built-in rows' best wall times, for the summary against the target
// "every built-in row <= 0.05 s wall idle" (issue 26).
std::vector<std::pair<std::string, double>>& builtin_rows() {
    static std::vector<std::pair<std::string, double>> rows;
    return rows;
}

void print_builtin_row_summary() {
    constexpr double Target = 0.05;
    std::vector<std::string> over;
    for (const auto& [name, wall] : builtin_rows())
        if (wall > Target) over.push_back(fmt::format("{} {:.3f}", name, wall));
    fmt::print("built-in rows over {} s wall (target: none, on 2 idle cores): {} of {}{}{}\n", Target, over.size(),
               builtin_rows().size(), over.empty() ? "" : ": ", fmt::join(over, ", "));
}

// Best wall time of `repeats` runs, printed as one row.
TimedCase time_case_result(const checks::Chi2Case& c, int repeats) {
    Timing best{1e30, 0};
    stats::Chi2Result fastest;
    for (int i = 0; i < repeats; ++i) {
        stats::Chi2Result r;
        const Timing t = time_run(c, uint64_t(i), &r);
        if (t.wall < best.wall) {
            best = t;
            fastest = r;
        }
    }
    builtin_rows().emplace_back(c.name, best.wall);
    fmt::print("  {:<62} {:6.3f} {:6.3f}   {:6.3f} {:6.3f} {:>9}{}\n", c.name, best.wall, best.cpu,
               fastest.sampling_seconds, fastest.integration_seconds, fastest.pdf_evaluations,
               fastest.accepted ? "" : "  (rejected: " + fastest.reason + ")");
    return {best, fastest};
}

Timing time_case(const checks::Chi2Case& c, int repeats) { return time_case_result(c, repeats).best; }

// The light-sampling rows (issue 24, "Speed"): each built-in emitter's
// 1M-sample chi2 as `warpbench chi2 --emitter KIND` makes it (distance 3,
// theta 30, the seed's pilot run excluded), against the sphere's: target
// within 2x. A new emitter is one more name here.
const std::vector<std::string> EmitterRows = {"sphere",   "rectangle", "disk",
                                              "cube",     "mesh",      "constant",
                                              "envmap",   "envmap_black_rows", "envmap_1x1"};

void time_emitters(const BenchOptions& o) {
    fmt::print("emitters, as `warpbench chi2 --emitter KIND` (1M samples, 40 x 20 cells), best of {}{}; target <= 2x the sphere's\n",
               o.repeats, o.cubature_only ? ", 2D cubature only (--cubature-only)" : "");
    Timing sphere{0, 0};
    for (const std::string& kind : EmitterRows) {
        checks::Chi2Request request;
        request.emitter = kind;
        checks::Chi2Case c = checks::make_chi2_case(request);
        if (o.cubature_only) c.resolve_edges = false;
        const TimedCase t = time_case_result(c, o.repeats);
        if (kind == "sphere") sphere = t.best;
        const double ratio = t.best.wall / sphere.wall;
        fmt::print("    cpu: sampling {:.3f} s, binning {:.3f} s, integration {:.3f} s; {} cells edge-resolved, "
                   "integration {}; {:.2f}x the sphere's wall, {:.2f}x its cpu: {}\n",
                   t.fastest.sampling_cpu_seconds, t.fastest.binning_cpu_seconds, t.fastest.integration_cpu_seconds,
                   t.fastest.edge_cells,
                   t.fastest.integration_converged ? "converged" : "NOT converged", ratio, t.best.cpu / sphere.cpu,
                   ratio <= 2 ? "met" : "MISSED");
    }
}

Timing time_check(checks::SuiteLevel level) {
    checks::SuiteOptions options;
    options.level = level;
    return timed([&] { checks::run_suite(options); });
}

// The histogram view's re-test when a slider moves (app/core/chi2_binding:
// make_chi2_case + run_chi2 on the selection, 65 536 samples): the same two
// calls on the view's default selection and on a GGX conductor, best of
// `repeats` (target: one frame, 33 ms).
void time_gui_retests(int repeats) {
    fmt::print("GUI histogram re-test (make_chi2_case + run_chi2, 65 536 samples, as on a slider drag), best of {}\n", repeats);
    const std::vector<checks::Chi2Request> requests = {
        {"", "roughdielectric", "", {{"alpha", "0.1"}, {"distribution", "beckmann"}}, 40, 0, 1 << 16, 1, 0, 0.01, ""},
        {"", "roughconductor", "", {{"alpha", "0.3"}, {"distribution", "ggx"}}, 40, 0, 1 << 16, 1, 0, 0.01, ""},
    };
    for (const checks::Chi2Request& request : requests) {
        Timing best{1e30, 0};
        std::string name;
        for (int i = 0; i < repeats; ++i) {
            const Timing t = timed([&] {
                const checks::Chi2Case c = checks::make_chi2_case(request);
                checks::run_chi2(c, request);
                name = c.name;
            });
            if (t.wall < best.wall) best = t;
        }
        fmt::print("  {:<62} {:6.1f} ms wall {:6.1f} ms cpu  {}\n", name, 1e3 * best.wall, 1e3 * best.cpu,
                   best.wall <= 0.033 ? "met (<= 33 ms)" : "MISSED (target <= 33 ms)");
    }
}

checks::Chi2Case warp(const std::string& name, std::map<std::string, std::string> params, float theta = 0) {
    return checks::make_warp_case(name, checks::ParamList(std::move(params)), theta, 0, 0);
}

checks::Chi2Case bsdf(const std::string& type, const std::vector<std::pair<std::string, std::string>>& params) {
    return checks::make_bsdf_case(checks::make_bsdf_setup(type, params), checks::incident_direction(60), 0);
}

// "name k=v k=v": a warp's or a BSDF's case (BSDFs at theta 60 degrees).
checks::Chi2Case object_case(const std::string& spec) {
    std::istringstream words(spec);
    std::string name, word;
    words >> name;
    std::vector<std::pair<std::string, std::string>> params;
    while (words >> word) {
        const size_t eq = word.find('=');
        if (eq == std::string::npos) throw InputError(fmt::format("--pair '{}': expected k=v, got '{}'", spec, word));
        params.emplace_back(word.substr(0, eq), word.substr(eq + 1));
    }
    const auto warps = checks::warp_names();
    if (std::find(warps.begin(), warps.end(), name) != warps.end() || find_plugin_warp(name))
        return warp(name, std::map<std::string, std::string>(params.begin(), params.end()));
    return bsdf(name, params);
}

// A plugin's objects against the built-ins of the same math: the time of
// each and their ratio (target: the plugin within 1.3x, docs/performance.md).
void time_pairs(const BenchOptions& o) {
    fmt::print("plugin objects against built-ins (--pair), seconds per 1M-sample chi2 test, best of {}\n", o.repeats);
    for (const std::string& pair : o.pairs) {
        const size_t vs = pair.find(" vs ");
        if (vs == std::string::npos) throw InputError(fmt::format("--pair '{}': expected 'PLUGIN_OBJECT ... vs BUILTIN ...'", pair));
        const Timing plugin = time_case(object_case(pair.substr(0, vs)), o.repeats);
        const Timing builtin = time_case(object_case(pair.substr(vs + 4)), o.repeats);
        fmt::print("  plugin / built-in: wall {:.2f}x, cpu {:.2f}x (target <= 1.3x)\n", plugin.wall / builtin.wall,
                   plugin.cpu / builtin.cpu);
    }
}

int run_bench(const BenchOptions& o) {
    fmt::print("machine: {} hardware threads; load average {}\n", std::thread::hardware_concurrency(), load_average());
    fmt::print("seconds per 1M-sample chi2 test, best of {} by wall time (target <= 0.25 s wall per sphere test on 2 idle cores;\n"
               "cpu = CPU seconds of all threads, about 2x the idle wall time on 2 cores)\n",
               o.repeats);
    fmt::print("  {:<62} {:>6} {:>6}   {:>6} {:>6} {:>9}\n", "test", "wall", "cpu", "sample", "integr", "pdf evals");
    load_plugins(o.plugins);
    if (!o.pairs.empty()) {
        time_pairs(o);
        return ExitOk;
    }
    time_emitters(o);
    if (o.emitters_only) {
        print_builtin_row_summary();
        fmt::print("load average after: {}\n", load_average());
        return ExitOk;
    }
    // The rows compared with Mitsuba's chi2, by the name its script prints.
    const std::map<std::string, checks::Chi2Case> compared = {
        {"roughconductor ggx alpha=0.3", bsdf("roughconductor", {{"alpha", "0.3"}, {"distribution", "ggx"}})},
        {"roughdielectric beckmann alpha=0.3", bsdf("roughdielectric", {{"alpha", "0.3"}, {"distribution", "beckmann"}})},
        {"roughconductor beckmann alpha=0.01", bsdf("roughconductor", {{"alpha", "0.01"}, {"distribution", "beckmann"}})},
    };
    for (const checks::Chi2Case& c : {
             warp("uniform_sphere", {}),
             warp("cosine_hemisphere", {}),
             warp("ggx", {{"alpha", "0.1"}}),
             warp("beckmann", {{"alpha", "0.001"}}),
             warp("ggx_visible", {{"alpha", "0.3"}}, 60),
             warp("beckmann_visible", {{"alpha", "0.3"}}, 60),
             bsdf("diffuse", {}),
             bsdf("microfacet", {}),
             bsdf("roughconductor", {{"alpha", "0.3"}, {"distribution", "beckmann"}, {"sample_visible", "false"}}),
             bsdf("roughconductor", {{"alpha", "0.3"}, {"distribution", "beckmann"}}),
             bsdf("roughdielectric", {{"alpha", "0.3"}, {"distribution", "ggx"}}),
             bsdf("roughdielectric", {{"alpha", "0.3"}, {"distribution", "beckmann"}, {"sample_visible", "false"}}),
             bsdf("roughdielectric", {{"alpha", "0.001"}, {"distribution", "beckmann"}}),
         })
        time_case(c, o.repeats);
    OurChi2Runs ours;
    for (const auto& [name, c] : compared) {
        time_case(c, o.repeats);
        ours[name] = [&c = c](int round) { return time_run(c, uint64_t(round)).wall; };
    }
    print_builtin_row_summary();
    if (!o.no_mitsuba) print_mitsuba_chi2_rows({o.mitsuba.python, o.mitsuba.script, o.repeats}, ours);
    time_gui_retests(o.repeats);
    print_python_bench_row(o.repeats);
    if (!o.skip_check) {
        const Timing quick = time_check(checks::SuiteLevel::Quick);
        fmt::print("check --quick: wall {:.1f} s, cpu {:.1f} s (target <= 15 s wall)\n", quick.wall, quick.cpu);
        const Timing full = time_check(checks::SuiteLevel::Default);
        fmt::print("check:         wall {:.1f} s, cpu {:.1f} s (target <= 90 s wall)\n", full.wall, full.cpu);
    }
    fmt::print("load average after: {}\n{}\n", load_average(), peak_rss_line());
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
    add_plugin_option(chi2, o->plugins);
    chi2->add_flag("--emitters-only", o->emitters_only, "time only the emitter rows");
    chi2->add_flag("--cubature-only", o->cubature_only,
                   "emitter rows with the 2D cubature alone, without the edge-resolving rule (the numbers before it)");
    chi2->add_flag("--no-mitsuba", o->no_mitsuba, "skip the rows timed against Mitsuba 3's own chi2 test");
    chi2->add_option("--python", o->mitsuba.python, "Python interpreter with Mitsuba 3 (for scripts/mitsuba-chi2-bench)")
        ->capture_default_str();
    chi2->add_option("--mitsuba-script", o->mitsuba.script, "the Mitsuba chi2 helper")->capture_default_str();
    chi2->add_option("--pair", o->pairs,
                     "'OBJECT k=v ... vs BUILTIN k=v ...': a plugin's BSDF or warp timed beside the built-in of the same math "
                     "(only the pairs are timed)");
    const Subcommand render = add_bench_render_command(*bench);
    return {bench, [o, chi2, render] { return chi2->parsed() ? run_bench(*o) : render.run(); }};
}

}  // namespace wb::cli
