// SIMD kernel of an area light's samples (area_emission_kernels.cpp, one
// build per instruction set; renderer/core/simd_isa.h).
#pragma once

#include "renderer/core/simd_isa.h"
#include "renderer/emitters/emitter.h"

#include <cstddef>

// out[i]: the sample (area_emission_formulas.h) of q[i]'s direction and
// normal drawn with density pdf[i], for a light of the given radiance.
WB_SIMD_DECLARE(void, area_emission_samples_n,
                (size_t n, const wb::EmitterQuery* q, const float* pdf, const wb::Color3f& radiance, wb::EmitterSample* out))
