// `warpbench chi2 (--warp NAME | --bsdf TYPE) ...`: one chi-square test of a
// warp or a BSDF against its pdf; exit 0 accepted, 1 rejected, 2 bad input.
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

Subcommand add_chi2_command(CLI::App& app);

}  // namespace wb::cli
