// Shared by the libFuzzer targets: each feeds one input to a loader and
// accepts exactly one outcome besides success, a clean wb::InputError. Any
// other exception escapes, and libFuzzer reports it as a crash.
#pragma once

#include "renderer/core/log.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace wb::fuzz {

// Scene inputs stand for a file in scenes/cbox/, so the shipped meshes resolve.
inline const std::string VirtualScenePath = WARPBENCH_SOURCE_DIR "/scenes/cbox/fuzz.xml";

inline std::string as_text(const uint8_t* data, size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// Warnings (unused properties, ...) are expected on fuzzed input; printing
// them would only slow the fuzzer down.
inline void silence_warnings() { set_warning_sink([](const std::string&) {}); }

template <typename Load>
int expect_clean(Load&& load) {
    try {
        load();
    } catch (const InputError& e) {
        // Every message names what was expected; an empty one is a bug.
        if (std::string(e.what()).empty()) __builtin_trap();
    }
    return 0;
}

}  // namespace wb::fuzz
