// Fuzzes the scene parser, both dialects: XML, dialect detection, the
// Mitsuba (defaults, $substitution, refs) and Nori front ends, property and
// transform grammar. fuzz_scene_build goes on to build what parses.
#include "renderer/scene/scene.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    wb::fuzz::silence_warnings();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return wb::fuzz::expect_clean(
        [&] { wb::parse_scene_string(wb::fuzz::as_text(data, size), wb::fuzz::VirtualScenePath); });
}
