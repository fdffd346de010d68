// `warpbench check [--seed K] [--quick|--full] [--json FILE] [--junit FILE]`:
// the whole validation suite; exit 0 iff every correct case passes and every
// zoo case is caught.
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

Subcommand add_check_command(CLI::App& app);

}  // namespace wb::cli
