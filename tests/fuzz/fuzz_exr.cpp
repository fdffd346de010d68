// Fuzzes the OpenEXR reader (header, channels, render attributes, pixels)
// on bytes in memory. Images are limited to 4096 pixels here: a few header
// bytes can legitimately describe a 16384^2 image, which is correct to
// read but would only make the fuzzer slow.
#include "renderer/image/exr.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return wb::fuzz::expect_clean(
        [&] { wb::read_exr_from_memory(reinterpret_cast<const char*>(data), size, "fuzz.exr", 1 << 12); });
}
