// Sample generators. The only kind needed so far is `independent`: uniform
// variates from PCG32, seeded deterministically per (pixel, sample index,
// seed) so that an image is bit-identical whatever the thread count or the
// order in which tiles are rendered.
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/pcg32.h"

#include <algorithm>

namespace wb {

class IndependentSampler {
public:
    explicit IndependentSampler(uint32_t sample_count = 1, uint64_t seed = 0)
        : sample_count_(sample_count), seed_(seed) {}

    uint32_t sample_count() const { return sample_count_; }
    void set_sample_count(uint32_t n) { sample_count_ = n; }
    uint64_t seed() const { return seed_; }
    void set_seed(uint64_t s) { seed_ = s; }

    // Positions the generator at the start of sample `index` of `pixel`.
    // Every (pixel, index, seed) triple selects its own PCG32 stream.
    void start_pixel_sample(const Point2i& pixel, uint32_t index) {
        const uint64_t pixel_key = (static_cast<uint64_t>(static_cast<uint32_t>(pixel.y())) << 32) |
                                   static_cast<uint32_t>(pixel.x());
        rng_.seed(hash_combine(seed_, pixel_key), hash_combine(pixel_key, index));
    }

    // For uses with no pixel (validation tests): one stream per index.
    void start_stream(uint64_t stream) { rng_.seed(hash_combine(seed_, stream), stream); }

    float next_1d() { return std::min(rng_.next_float(), OneMinusEpsilon); }
    Point2f next_2d() {
        const float u = next_1d();
        return {u, next_1d()};
    }
    // The next n next_1d() values, in order.
    void next_1d_n(size_t n, float* out) { next_1d_columns(n, 1, &out); }
    // The next n * columns next_1d() values as columns: out[c][s] is value
    // columns * s + c (PCG32::next_float_columns; its floats never exceed
    // OneMinusEpsilon = 1 - 2^-23, so next_1d's clamp changes none of them).
    void next_1d_columns(size_t n, size_t columns, float* const* out) { rng_.next_float_columns(n, columns, out); }

    PCG32& rng() { return rng_; }

private:
    uint32_t sample_count_;
    uint64_t seed_;
    PCG32 rng_;
};

using Sampler = IndependentSampler;

}  // namespace wb
