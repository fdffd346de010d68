#include "renderer/core/simd_isa.h"

#include <xsimd/xsimd.hpp>

#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace wb::simd {
namespace {

Isa best_available() {
    const auto a = xsimd::available_architectures();
    // The AVX-512 kernels are compiled for F, CD, DQ, BW and VL (WB_SIMD_FLAGS_avx512
    // in CMakeLists.txt): a CPU with F alone (Xeon Phi) runs the AVX2 ones.
    if (a.avx512f && a.avx512cd && a.avx512dq && a.avx512bw && __builtin_cpu_supports("avx512vl")) return Isa::Avx512;
    if (a.avx2) return Isa::Avx2;
    if (a.sse4_2) return Isa::Sse42;
    return Isa::Sse2;
}

Isa requested_or(Isa best) {
    const char* name = std::getenv("WARPBENCH_SIMD");
    if (!name) return best;
    for (Isa isa : {Isa::Sse2, Isa::Sse42, Isa::Avx2, Isa::Avx512})
        if (to_string(isa) == name && isa <= best) return isa;
    return best;
}

std::optional<Isa>& forced_isa() {
    static std::optional<Isa> isa;
    return isa;
}

}  // namespace

Isa active_isa() {
    static const Isa isa = requested_or(best_available());
    return forced_isa().value_or(isa);
}

std::vector<Isa> available_isas() {
    std::vector<Isa> out;
    for (Isa isa : {Isa::Sse2, Isa::Sse42, Isa::Avx2, Isa::Avx512})
        if (isa <= best_available()) out.push_back(isa);
    return out;
}

ScopedIsa::ScopedIsa(Isa isa) : previous_(forced_isa()) {
    if (isa > best_available()) throw std::invalid_argument("ScopedIsa: this CPU does not run " + to_string(isa));
    forced_isa() = isa;
}
ScopedIsa::~ScopedIsa() { forced_isa() = previous_; }

std::string to_string(Isa isa) {
    switch (isa) {
        case Isa::Sse2: return "sse2";
        case Isa::Sse42: return "sse4.2";
        case Isa::Avx2: return "avx2";
        case Isa::Avx512: return "avx512";
    }
    return "?";
}

int float_lanes(Isa isa) {
    switch (isa) {
        case Isa::Sse2:
        case Isa::Sse42: return 4;
        case Isa::Avx2: return 8;
        case Isa::Avx512: return 16;
    }
    return 1;
}

}  // namespace wb::simd
