// The verdict of a comparison, as `warpbench diff` gives it (and the Python
// module's compare()): which metric decides, and pass / warning / failure.
#pragma once

#include "validation/compare/comparison.h"

#include <optional>
#include <string>

namespace wb::compare {

// Ordered as OpenImageIO idiff's exit codes 0, 1, 2.
enum class Verdict { Pass = 0, Warning = 1, Failure = 2 };

const char* to_string(Verdict v);  // "PASS", "WARNING", "FAILURE"

struct VerdictOptions {
    // "z" (the two-sample z-test), "relmse", "mse" or "mae"; empty: z when
    // either image has variance channels, relmse otherwise.
    std::string metric;
    std::optional<double> fail;  // threshold of relmse/mse/mae (default 1e-3)
    std::optional<double> warn;
};

// The metric that decides for these images under these options; InputError
// for an unknown name.
std::string deciding_metric(const ImagePair& images, const VerdictOptions& options);

// The z-test: failure when it fails, a warning when it rejected any pixel.
// The others: failure above `fail` or with NaN/Inf pixels, a warning above
// `warn`.
Verdict judge(const Comparison& c, const std::string& metric, const VerdictOptions& options);

// Value of a threshold metric ("relmse", "mse", "mae").
double metric_value(const std::string& metric, const ImageMetrics& m);

}  // namespace wb::compare
