// `warpbench test FILE.xml`: runs a Nori test file (chi2test, ttest); one
// line per test; exit 0 iff all pass.
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

Subcommand add_test_command(CLI::App& app);

}  // namespace wb::cli
