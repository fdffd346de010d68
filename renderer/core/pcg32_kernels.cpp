// PCG32's outputs as floats, many lanes at a time (pcg32.h's formulas over
// 64-bit lanes).
#include "renderer/core/simd_target.h"
#include "renderer/core/pcg32.h"
#include "renderer/core/pcg32_kernels.h"

#include <cassert>

namespace wb::simd::WB_SIMD_ISA {
namespace {
using Words = xsimd::batch<uint64_t, Arch>;

// Low 32 bits of each lane times low 32 bits of each lane, as 64 bits
// (pmuludq, which SSE2 and AVX2 have).
template <class A>
xsimd::batch<uint64_t, A> multiply_low_halves(const xsimd::batch<uint64_t, A>& a, const xsimd::batch<uint64_t, A>& b) {
    if constexpr (std::is_same_v<A, xsimd::avx2>)
        return _mm256_mul_epu32(a, b);
    else
        return _mm_mul_epu32(a, b);
}

// The product modulo 2^64 of 64-bit lanes, which xsimd leaves to scalar
// code without AVX-512DQ (our AVX-512 kernels have it: simd_isa.cpp). With
// a = 2^32 a1 + a0 and b likewise, a b = a0 b0 + 2^32 (a1 b0 + a0 b1) mod 2^64.
template <class A>
xsimd::batch<uint64_t, A> times(const xsimd::batch<uint64_t, A>& a, uint64_t b) {
    using W = xsimd::batch<uint64_t, A>;
    if constexpr (std::is_same_v<A, xsimd::avx512f>) {
        return _mm512_mullo_epi64(a, W(b));
    } else {
        const W b0(b & 0xffffffffu), b1(b >> 32);
        return multiply_low_halves(a, b0) + ((multiply_low_halves(W(a >> 32), b0) + multiply_low_halves(a, b1)) << 32);
    }
}

// The 64-bit words of PCG32's state, for pcg32_formula::step.
struct State {
    Words w;
    friend State operator*(const State& a, uint64_t b) { return {times(a.w, b)}; }
    friend State operator+(const State& a, uint64_t b) { return {a.w + Words(b)}; }
};

// m 2^-23 for the top 23 bits m of each 32-bit output: the value of
// PCG32::to_float (1.m - 1 is exact), through doubles, since m + 2^52 has
// m as its mantissa.
Doubles unit_doubles(const Words& output) {
    const Words magic(0x4330000000000000u);
    return (xsimd::bitwise_cast<Doubles>((output >> 9) | magic) - Doubles(0x1p52)) * Doubles(0x1p-23);
}
}  // namespace

void pcg32_float_columns(size_t n, size_t columns, size_t lanes, const uint64_t* first_states, uint64_t jump_multiplier,
                         uint64_t jump_plus, float* const* out) {
    constexpr size_t MaxColumns = 4, W = Words::size;
    static_assert(Floats::size == 2 * W);
    assert(lanes == Floats::size && columns <= MaxColumns);
    (void)lanes;
    // Column c, lanes [0, W) and [W, 2W): the states of samples j, their
    // output columns * j + c.
    State low[MaxColumns], high[MaxColumns];
    for (size_t c = 0; c < columns; ++c) {
        alignas(64) uint64_t lane_states[2 * W];
        for (size_t j = 0; j < 2 * W; ++j) lane_states[j] = first_states[columns * j + c];
        low[c] = {Words::load_aligned(lane_states)};
        high[c] = {Words::load_aligned(lane_states + W)};
    }
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        for (size_t c = 0; c < columns; ++c) {
            const Floats u = detail::narrow(unit_doubles(pcg32_formula::output(low[c].w)),
                                            unit_doubles(pcg32_formula::output(high[c].w)));
            store_lanes(out[c], u, first, count);
            low[c] = pcg32_formula::step(low[c], jump_multiplier, jump_plus);
            high[c] = pcg32_formula::step(high[c], jump_multiplier, jump_plus);
        }
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
