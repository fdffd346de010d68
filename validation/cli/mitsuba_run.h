// Mitsuba 3 renders for `warpbench bench render`: runs scripts/mitsuba-bench
// (Python) as a subprocess and reads back what it rendered and how fast.
#pragma once

#include "renderer/image/image.h"

#include <optional>
#include <string>

namespace wb::cli {

struct MitsubaRequest {
    std::string python = "python3";
    std::string script;  // scripts/mitsuba-bench
    std::string scene;
    std::string variant;  // llvm_ad_rgb, scalar_rgb
    double seconds = 0;   // render time budget (JIT compilation excluded)
    int threads = 0;
};

struct MitsubaRun {
    // Empty when the run worked; otherwise why not (e.g. "mitsuba is not
    // importable: ...", or the script's error), and nothing else is set.
    std::string skipped;
    std::string version;
    double jit_seconds = 0;     // kernel compilation (llvm), reported apart
    double render_seconds = 0;  // the timed batches
    uint64_t spp = 0;
    double samples_per_second = 0;
    Image image;  // R, G, B: the mean of the batches
};

// Runs the helper. Mitsuba being absent, the variant unusable (the script's
// exit code 3) or the script failing gives `skipped`, never an exception:
// the benchmark's own rows do not depend on Mitsuba.
MitsubaRun run_mitsuba(const MitsubaRequest& request);

}  // namespace wb::cli
