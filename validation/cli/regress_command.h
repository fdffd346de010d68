// `warpbench regress`: render the suite's cases and compare them with their
// references (see validation/regress/).
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

Subcommand add_regress_command(CLI::App& app);

}  // namespace wb::cli
