// `warpbench merge A.json B.json ...`: joins shard results of `warpbench
// regress --json` into one report, JUnit file or JSON.
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

Subcommand add_merge_command(CLI::App& app);

}  // namespace wb::cli
