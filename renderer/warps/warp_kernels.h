// SIMD kernels of the warps (warp_kernels.cpp, one build per instruction
// set; renderer/core/simd_isa.h), over arrays of variates.
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/simd_isa.h"

WB_SIMD_DECLARE(void, uniform_sphere_n, (size_t n, const wb::Point2f* u, wb::Vector3f* out))
WB_SIMD_DECLARE(void, cosine_hemisphere_n, (size_t n, const wb::Point2f* u, wb::Vector3f* out))
// MicrofacetDistribution::sample (microfacet_formulas.h) of alpha.
WB_SIMD_DECLARE(void, microfacet_sample_n, (size_t n, const wb::Point2f* u, float alpha, bool beckmann, wb::Vector3f* out))
// MicrofacetDistribution::sample_visible (microfacet_formulas.h,
// beckmann_visible_formulas.h) of alpha for the direction wi.
WB_SIMD_DECLARE(void, microfacet_visible_sample_n,
                (size_t n, const wb::Point2f* u, const wb::Vector3f& wi, float alpha, bool beckmann, wb::Vector3f* out))
// A PiecewiseConstant2D's tables, as its kernels read them.
namespace wb::warp {
struct PiecewiseTables {
    const float* marginal;          // height + 1 entries
    const int* marginal_guide;      // height
    const float* conditional;       // per row, width + 1
    const int* conditional_guide;   // per row, width
    const float* weights;           // row by row
    int width, height;
    float density_scale;
};
}  // namespace wb::warp
// PiecewiseConstant2D::sample (piecewise_constant_formulas.h) of n variates:
// the points and their densities.
WB_SIMD_DECLARE(void, piecewise_constant_2d_n,
                (size_t n, const wb::warp::PiecewiseTables& tables, const wb::Point2f* u, wb::Point2f* out, float* pdf))
// PiecewiseConstant2D::pdf (piecewise_constant_formulas.h) at n points, of the
// width x height weights (row by row) and the density scale.
WB_SIMD_DECLARE(void, piecewise_constant_pdf_n,
                (size_t n, const wb::Point2f* p, const float* weights, int width, int height, float density_scale, float* out))
