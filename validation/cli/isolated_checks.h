// `warpbench check --plugin LIB`: the plugin's suite, each of its objects in
// a child process (validation/process/child_process.h). A configuration that crashes, aborts or
// hangs becomes that configuration's failed record, with the signal or the
// time-out; the child is started again after it, and the run goes on.
#pragma once

#include "validation/checks/suite.h"

#include <string>

namespace wb::cli {

// Runs the plugin suite of options.plugin isolated. `idle_timeout`: seconds
// one record may take before its child is killed.
checks::SuiteResult run_isolated_plugin_suite(const checks::SuiteOptions& options, double idle_timeout);

// The child's side: runs the records of `object` (after `resume_after`),
// writing "start\t<name>" before each and "record\t<json>" after it on
// standard output. Returns the exit code.
int run_plugin_suite_child(const checks::SuiteOptions& options, const std::string& object,
                           const std::string& resume_after);

}  // namespace wb::cli
