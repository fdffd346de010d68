// Plugin code out of the GUI's process. A view's work on a plugin's BSDF or
// warp (the histogram's chi2 test, a sweep cell's chi2 and consistency
// checks) runs in a child: warpbench-gui re-runs itself headless
// (`/proc/self/exe --isolated-job JSON`, handled in main.cpp before any
// window exists) through validation/process/child_process.h, the spawner of
// `warpbench check --plugin`. The child loads the same plugins, runs the
// same library calls and writes its result as one JSON line; a plugin that
// segfaults, aborts or hangs kills the child only, and the view shows why
// ("the plugin crashed: signal 11 (SIGSEGV) in bsdf NAME alpha=0.001
// theta=60"). Built-in selections keep running in-process.
#pragma once

#include "app/core/chi2_binding.h"
#include "app/core/selection.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <string>

namespace wb::gui {

// The hidden option of the child mode (argv[1]); argv[2] is the job.
inline constexpr const char* IsolatedJobFlag = "--isolated-job";
// Runs one job in this (child) process; returns the exit status.
int run_isolated_job(const std::string& job_json);

// --plugin-timeout / --no-isolate of warpbench-gui.
void configure_isolation(bool enabled, double timeout_seconds);

// True when the selection runs a plugin's code and isolation is on.
bool runs_isolated(const Selection& selection);

// "bsdf NAME alpha=0.001 theta=60", "warp NAME k=v": the configuration, as
// `warpbench check` names its records.
std::string configuration_name(const Selection& selection);

// The chi2 test of the selection: in a child process when runs_isolated,
// else in-process (run_chi2). A crash or time-out of the child is a Chi2Run
// with `crash` set; a bad selection throws wb::InputError as run_chi2 does;
// `cancel` kills the child (then this throws).
Chi2Run chi2_for_view(const Selection& selection, double significance, const std::atomic<bool>* cancel);

// Other views' work (the explorer's geometry): a kind registered at static
// initialisation, run in the child with the job's `params`; it returns a
// JSON result and may fill `blob` with binary data (a point cloud), passed
// back through a temporary file.
using IsolatedWork = std::function<nlohmann::json(const Selection&, const nlohmann::json& params, std::string& blob)>;
bool register_isolated_work(const std::string& kind, IsolatedWork work);
struct IsolatedResult {
    nlohmann::json result;  // null when the child died
    std::string blob;
    std::string crash;      // why it died (crash_message), else empty
};
// Throws InputError / std::runtime_error as the work did in the child, and
// std::runtime_error("cancelled") when `cancel` was set.
IsolatedResult run_isolated(const std::string& kind, const Selection& selection, const nlohmann::json& params,
                            const std::atomic<bool>* cancel);

// One sweep cell: the chi2 test, then the consistency check.
struct CellRun {
    Chi2Run chi2;
    ConsistencyRun consistency;
    std::string crash;  // set when the child died (in either check)
};
CellRun cell_for_view(const Selection& selection, double significance, uint64_t consistency_samples,
                      const std::atomic<bool>* cancel);

}  // namespace wb::gui
