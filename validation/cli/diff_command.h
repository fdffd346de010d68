// `warpbench diff TEST.exr REF.exr`: one comparison, with idiff's exit
// codes (0 pass, 1 warn, 2 fail, 3 size mismatch, 4 file error).
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

Subcommand add_diff_command(CLI::App& app);

}  // namespace wb::cli
