// The Python row of `warpbench bench chi2`: python/bench/numpy_cosine.py (a numpy
// cosine-hemisphere sampler through warpbench.chi2, 1M samples) run by the
// interpreter the module was built for, with this build's module. A
// subprocess rather than an embedded interpreter: the executable then
// does not link libpython, and the row measures exactly what a user's
// `python3` script gets (import, numpy, the GIL hand-offs).
#pragma once

#include <string>

namespace wb::cli {

// Prints the row (or why it was skipped: the module was not built, the
// script failed) in the format of the other rows.
void print_python_bench_row(int repeats);

}  // namespace wb::cli
