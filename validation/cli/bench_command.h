// `warpbench bench`, the parent of the benchmarks (bench render is in
// bench_render_command.h). `warpbench bench chi2`: seconds per 1M-sample chi2 test (sampling,
// integration, statistic) for representative warps and BSDFs, and the wall
// time of `check` and `check --quick`. A benchmark, not a test: it prints
// numbers against the targets and always exits 0 unless a test errs.
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

Subcommand add_bench_command(CLI::App& app);

}  // namespace wb::cli
