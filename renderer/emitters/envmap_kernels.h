// SIMD kernels of the environment map (envmap_kernels.cpp, one build per
// instruction set; renderer/core/simd_isa.h): envmap_formula over arrays.
#pragma once

#include "renderer/core/color.h"
#include "renderer/core/math.h"
#include "renderer/core/simd_isa.h"

#include <cstddef>

// For the distribution's points s: the world direction sample() returns,
// its uv on the image and sin theta there (envmap_formula::sampled_direction;
// the matrices row by row).
WB_SIMD_DECLARE(void, envmap_sampled_directions_n,
                (size_t n, const wb::Point2f* s, float u_offset, const float* to_world, const float* from_world,
                 wb::Vector3f* wi, wb::Point2f* uv, float* sin_theta))
// For world directions wi: their uv on the image and sin theta there (envmap_formula::image_point).
WB_SIMD_DECLARE(void, envmap_image_points_n,
                (size_t n, const wb::Vector3f* wi, const float* from_world, wb::Point2f* uv, float* sin_theta))
// The bilinear lookup (envmap_formula::bilinear_lookup) at each uv, of the
// width x height RGB texels `rgb` (row by row), times scale.
WB_SIMD_DECLARE(void, envmap_radiance_n,
                (size_t n, const wb::Point2f* uv, const float* rgb, int width, int height, float scale, wb::Color3f* out))
