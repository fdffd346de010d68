// Running this executable again as a child process with a time limit, so
// that code of unknown quality (a user's plugin) that crashes, aborts or
// hangs takes down the child and not the run that asked for it. Used by
// `warpbench chi2|check --plugin` (validation/cli) and by warpbench-gui's
// views (app/core/isolated_job.h).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace wb::process {

struct ChildOutcome {
    bool timed_out = false;  // killed after `idle_timeout` seconds without output
    bool cancelled = false;  // killed because the caller cancelled
    int exit_code = -1;      // when it exited
    int signal = 0;          // when a signal ended it
    std::string stderr_tail;  // its last lines of standard error
    // "exited with 2", "killed by signal 11 (SIGSEGV)", "timed out after 60 s without progress"
    std::string describe(double idle_timeout) const;
    bool clean() const { return !timed_out && !cancelled && signal == 0 && exit_code == 0; }
};

// Runs /proc/self/exe with `args` (argv[1...]). Each line the child writes to
// standard output goes to `on_line` (without the newline); its standard error
// is passed through and its tail kept. The child is killed (SIGKILL) when
// `idle_timeout` seconds pass without a line on standard output, or as soon
// as `*cancel` becomes true (then the outcome is `cancelled`).
ChildOutcome run_self(const std::vector<std::string>& args, double idle_timeout,
                      const std::function<void(const std::string&)>& on_line,
                      const std::atomic<bool>* cancel = nullptr);

}  // namespace wb::process
