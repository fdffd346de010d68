#include "validation/cli/command.h"

#include "renderer/core/log.h"

#include <cstdio>

namespace wb::cli {

int run_reporting_errors(const Subcommand& command) {
    try {
        return command.run();
    } catch (const InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return ExitInputError;
    }
}

}  // namespace wb::cli
