#include "validation/cli/interrupt.h"

namespace wb::cli {

std::atomic<bool> interrupt_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only touch lock-free atomics");

namespace {
extern "C" void request_interrupt(int) { interrupt_requested.store(true); }
}  // namespace

InterruptScope::InterruptScope() {
    interrupt_requested = false;
    struct sigaction action {};
    action.sa_handler = request_interrupt;
    sigemptyset(&action.sa_mask);
    // The handler resets itself, so that a second Ctrl-C kills.
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &previous_);
}

InterruptScope::~InterruptScope() { sigaction(SIGINT, &previous_, nullptr); }

}  // namespace wb::cli
