// Ctrl-C as a clean stop: while an InterruptScope lives, the first SIGINT
// only sets a flag that long jobs (renders, regress cases) poll; a second
// one kills the process as usual. Commands then write what is finished and
// exit with ExitInterrupted (130).
#pragma once

#include <atomic>
#include <csignal>

namespace wb::cli {

// Set by the first SIGINT inside an InterruptScope.
extern std::atomic<bool> interrupt_requested;

class InterruptScope {
public:
    InterruptScope();
    ~InterruptScope();
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

private:
    struct sigaction previous_ {};
};

}  // namespace wb::cli
