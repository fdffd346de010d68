// SIMD kernels of a convex mesh's sight (convex_sight_formulas.h) for many
// points seen from one reference point (convex_sight_kernels.cpp, one build
// per instruction set; renderer/core/simd_isa.h).
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/simd_isa.h"
#include "renderer/shapes/convex_sight_formulas.h"

#include <cstddef>

// out[i]: the sight of point i (at byte i * stride of p) on its face with
// unit normal i (at byte i * stride of n) from ref, ref_outside being
// convex_sight::outside(hull, ref).
WB_SIMD_DECLARE(void, convex_sights_n,
                (size_t n, const wb::convex_sight::Hull& hull, const wb::Point3f& ref, bool ref_outside,
                 const wb::Point3f* p, const wb::Normal3f* normal, size_t stride, wb::convex_sight::Sight* out))
