// `warpbench bench render`: the speed of the path tracer. Renders each scene
// (default cbox and veach) for the same time with our integrator (the
// scene's, Mitsuba's `path`: MIS) and, when the `mitsuba` Python package is
// importable, with Mitsuba 3 llvm_ad_rgb and scalar_rgb on the same file
// (scripts/mitsuba-bench); prints samples/s, rays/s and relMSE against the
// committed reference, the ratios against the targets, the traversal
// ceiling (traversal_ceiling.h) and peak RSS against image buffers + 64 MiB.
// A benchmark, not a test: it reports targets met or missed and exits 0.
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

// Adds `render` under the `bench` command.
Subcommand add_bench_render_command(CLI::App& bench);

}  // namespace wb::cli
