// PCG32 random number generator (O'Neill 2014, "PCG: A Family of Simple Fast
// Space-Efficient Statistically Good Algorithms for Random Number
// Generation"): a 64-bit LCG whose output is permuted by a xorshift and a
// random rotation (the XSH-RR output function).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace wb {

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
        state_ = old * Multiplier + inc_;
        return output(old);
    }

    // The next n outputs, exactly as n calls of next_uint() give them, from
    // four states at a time: s_{k+4} = a^4 s_k + c (a + 1)(a^2 + 1), the
    // LCG four steps on, so that the four multiply chains overlap instead of
    // each step waiting for the one before (the checks draw 3 * 10^6
    // variates per chi2 test).
    void next_uints(size_t n, uint32_t* out) {
        constexpr size_t Chains = 4;
        uint64_t states[Chains], jump_mult = 1, jump_plus = 0;
        for (size_t k = 0; k < Chains; ++k) {
            states[k] = k == 0 ? state_ : states[k - 1] * Multiplier + inc_;
            jump_plus = jump_plus * Multiplier + inc_;
            jump_mult *= Multiplier;
        }
        size_t i = 0;
        for (; i + Chains <= n; i += Chains)
            for (size_t k = 0; k < Chains; ++k) {
                out[i + k] = output(states[k]);
                states[k] = states[k] * jump_mult + jump_plus;
            }
        state_ = states[0];  // the state after i outputs
        for (; i < n; ++i) out[i] = next_uint();
    }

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

    // Jumps `delta` steps ahead in O(log delta) (Brown 1994, "Random Number
    // Generation with Arbitrary Stride").
    void advance(uint64_t delta) {
        uint64_t cur_mult = Multiplier, cur_plus = inc_, acc_mult = 1, acc_plus = 0;
        while (delta > 0) {
            if (delta & 1) {
                acc_mult *= cur_mult;
                acc_plus = acc_plus * cur_mult + cur_plus;
            }
            cur_plus = (cur_mult + 1) * cur_plus;
            cur_mult *= cur_mult;
            delta >>= 1;
        }
        state_ = acc_mult * state_ + acc_plus;
    }

    bool operator==(const PCG32&) const = default;

private:
    // XSH-RR: the state's high bits xorshifted, then rotated by its top five.
    static uint32_t output(uint64_t old) {
        const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
    }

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
