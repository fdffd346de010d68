// Fuzzes the regression suite reader (validation/regress/suite.cpp): JSON
// syntax, then the cases, defaults, budgets and thresholds it holds.
#include "tests/fuzz/fuzz_input.h"
#include "validation/regress/suite.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return wb::fuzz::expect_clean(
        [&] { wb::regress::parse_suite(wb::fuzz::as_text(data, size), WARPBENCH_SOURCE_DIR "/scenes/fuzz.json"); });
}
