// PCG32 random number generator (O'Neill 2014, "PCG: A Family of Simple Fast
// Space-Efficient Statistically Good Algorithms for Random Number
// Generation"): a 64-bit LCG whose output is permuted by a xorshift and a
// random rotation (the XSH-RR output function).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace wb {

// The generator's two formulas over a word type: uint64_t for one state, or
// a SIMD batch of 64-bit lanes for several (pcg32_kernels.cpp), so that the
// batched columns are the one-at-a-time sequence by construction.
namespace pcg32_formula {
// One LCG step, or k steps at once with (multiplier, plus) = (a^k, c (a^(k-1) + ... + 1)).
template <class Word>
Word step(const Word& state, uint64_t multiplier, uint64_t plus) {
    return state * multiplier + plus;
}

// XSH-RR: the state's high bits xorshifted, then rotated right by its top
// five (O'Neill 2014, section 6.3.1); the 32-bit result in the low half.
template <class Word>
Word output(const Word& old) {
    const Word xorshifted = (((old >> 18) ^ old) >> 27) & Word(0xffffffffu);
    const Word rot = old >> 59;
    return ((xorshifted >> rot) | (xorshifted << ((Word(0) - rot) & Word(31)))) & Word(0xffffffffu);
}
}  // namespace pcg32_formula

class PCG32 {
public:
    static constexpr uint64_t DefaultState = 0x853c49e6748fea9bULL;
    static constexpr uint64_t DefaultStream = 0xda3e39cb94b95bdbULL;
    static constexpr uint64_t Multiplier = 6364136223846793005ULL;

    PCG32() : state_(DefaultState), inc_(DefaultStream) {}
    PCG32(uint64_t init_state, uint64_t init_sequence) { seed(init_state, init_sequence); }

    // Selects stream `init_sequence` (any value) and a position in it.
    void seed(uint64_t init_state, uint64_t init_sequence) {
        state_ = 0;
        inc_ = (init_sequence << 1u) | 1u;
        next_uint();
        state_ += init_state;
        next_uint();
    }

    uint32_t next_uint() {
        const uint64_t old = state_;
        state_ = pcg32_formula::step(old, Multiplier, inc_);
        return output(old);
    }

    // next_float() for n samples of `columns` variates each, as columns:
    // out[c][s] is output number columns * s + c of the sequence. The state
    // moves on by n * columns outputs, as after that many next_float() calls.
    // In SIMD lanes (pcg32_kernels.cpp): each lane runs its own copy of the
    // LCG, columns * lanes steps ahead per group, so no lane waits for another.
    void next_float_columns(size_t n, size_t columns, float* const* out);

    // Uniform integer in [0, bound) without modulo bias (rejects the low tail).
    uint32_t next_uint(uint32_t bound) {
        const uint32_t threshold = (~bound + 1u) % bound;
        for (;;) {
            const uint32_t r = next_uint();
            if (r >= threshold) return r % bound;
        }
    }

    // Uniform float in [0, 1): 23 random mantissa bits in [1, 2), minus one.
    float next_float() { return to_float(next_uint()); }
    static float to_float(uint32_t random) {
        const uint32_t bits = (random >> 9) | 0x3f800000u;
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f - 1.0f;
    }

    // Uniform double in [0, 1) with 52 random mantissa bits.
    double next_double() {
        const uint64_t bits = (static_cast<uint64_t>(next_uint()) << 20) ^ next_uint();
        const uint64_t mantissa = (bits & ((1ULL << 52) - 1)) | 0x3ff0000000000000ULL;
        double d;
        std::memcpy(&d, &mantissa, sizeof d);
        return d - 1.0;
    }

    // The LCG `delta` steps at once: state -> multiplier * state + plus, in
    // O(log delta) (Brown 1994, "Random Number Generation with Arbitrary Stride").
    struct Jump {
        uint64_t multiplier, plus;
    };
    Jump jump(uint64_t delta) const {
        uint64_t cur_mult = Multiplier, cur_plus = inc_;
        Jump acc{1, 0};
        while (delta > 0) {
            if (delta & 1) acc = {acc.multiplier * cur_mult, acc.plus * cur_mult + cur_plus};
            cur_plus = (cur_mult + 1) * cur_plus;
            cur_mult *= cur_mult;
            delta >>= 1;
        }
        return acc;
    }
    void advance(uint64_t delta) {
        const Jump j = jump(delta);
        state_ = pcg32_formula::step(state_, j.multiplier, j.plus);
    }

    bool operator==(const PCG32&) const = default;

private:
    static uint32_t output(uint64_t old) { return static_cast<uint32_t>(pcg32_formula::output(old)); }

    uint64_t state_, inc_;
};

// Strong 64-bit mixing (the SplitMix64 finaliser, Steele et al. 2014), used to
// derive independent seeds from structured inputs such as pixel coordinates.
inline uint64_t mix_bits(uint64_t v) {
    v ^= v >> 30;
    v *= 0xbf58476d1ce4e5b9ULL;
    v ^= v >> 27;
    v *= 0x94d049bb133111ebULL;
    v ^= v >> 31;
    return v;
}

inline uint64_t hash_combine(uint64_t a, uint64_t b) { return mix_bits(a ^ (mix_bits(b) + 0x9e3779b97f4a7c15ULL)); }

}  // namespace wb
