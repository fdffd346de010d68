// The machine's load, printed by `warpbench bench` before and after its
// timings: a benchmark taken on a busy machine says so.
#pragma once

#include <string>

namespace wb::cli {

// "0.12 0.30 0.25 (1, 5, 15 min)" from /proc/loadavg, or "unknown".
std::string load_average();

}  // namespace wb::cli
