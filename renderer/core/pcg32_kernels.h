// The SIMD kernel of PCG32::next_float_columns (pcg32_kernels.cpp, one build
// per instruction set; renderer/core/simd_isa.h).
#pragma once

#include "renderer/core/simd_isa.h"

#include <cstddef>
#include <cstdint>

// out[c][s] = the float of output columns * s + c, for s < n, from the
// states of the first `lanes` samples (columns * lanes of them, in the
// sequence's order; lanes = simd::float_lanes of this instruction set) and
// the LCG's jump of columns * lanes steps.
WB_SIMD_DECLARE(void, pcg32_float_columns,
                (size_t n, size_t columns, size_t lanes, const uint64_t* first_states, uint64_t jump_multiplier,
                 uint64_t jump_plus, float* const* out))
