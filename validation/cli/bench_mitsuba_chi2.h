// The Mitsuba rows of `warpbench bench chi2` (issue 26): Mitsuba 3's own
// chi2 test (`mitsuba.chi2.ChiSquareTest`, llvm_ad_rgb, kernels compiled by
// an uncounted warm-up) on the same BSDFs, timed by scripts/mitsuba-chi2-bench
// in a subprocess, beside our time and the ratio (target <= 1.5x).
#pragma once

#include <functional>
#include <map>
#include <string>

namespace wb::cli {

struct MitsubaChi2Options {
    std::string python = "python3";
    std::string script = "scripts/mitsuba-chi2-bench";
    int repeats = 3;
};

// One run of our test of a case (its round number: the seed), its wall
// seconds, by the script's case name ("roughconductor ggx alpha=0.3", ...).
using OurChi2Runs = std::map<std::string, std::function<double(int round)>>;

// `repeats` rounds, each running ours then Mitsuba's on every case, so that
// each ratio compares two runs a few milliseconds apart (the machine's
// speed drifts by 2x within minutes). Prints a row per case: the best of
// each side, and the median of the paired ratios with their range, which
// the target is judged by; or why Mitsuba was skipped.
void print_mitsuba_chi2_rows(const MitsubaChi2Options& o, const OurChi2Runs& ours);

}  // namespace wb::cli
