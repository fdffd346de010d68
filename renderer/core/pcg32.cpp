#include "renderer/core/pcg32.h"

#include "renderer/core/pcg32_kernels.h"

#include <array>

namespace wb {

void PCG32::next_float_columns(size_t n, size_t columns, float* const* out) {
    constexpr size_t MaxColumns = 4, MaxLanes = 16;
    if (columns == 0) return;
    if (columns > MaxColumns) {
        for (size_t s = 0; s < n; ++s)
            for (size_t c = 0; c < columns; ++c) out[c][s] = next_float();
        return;
    }
    const size_t lanes = static_cast<size_t>(simd::float_lanes(simd::active_isa()));
    std::array<uint64_t, MaxColumns * MaxLanes> first_states;
    uint64_t state = state_;
    for (size_t k = 0; k < columns * lanes; ++k) {
        first_states[k] = state;
        state = pcg32_formula::step(state, Multiplier, inc_);
    }
    const Jump group = jump(columns * lanes);
    WB_SIMD_CALL(pcg32_float_columns, n, columns, lanes, first_states.data(), group.multiplier, group.plus, out);
    advance(n * columns);
}

}  // namespace wb
