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
// PiecewiseConstant2D::sample_n's arithmetic (warp_formulas.h), the table
// entries already looked up: for each sample the variate, the CDF values
// around it and the interval index, in rows then columns; writes the point
// before the cell-keeping fix-up and the density of the cell's weight.
namespace wb::warp {
struct PiecewiseLookup {
    wb::Point2f u;
    float row_lo, row_hi, column_lo, column_hi, weight;
    int row, column;
};
}  // namespace wb::warp
WB_SIMD_DECLARE(void, piecewise_constant_2d_n,
                (size_t n, const wb::warp::PiecewiseLookup* in, float inv_width, float inv_height, float density_scale,
                 wb::Point2f* out, float* pdf))
// PiecewiseConstant2D::pdf (warp_formulas.h) at n points, of the
// width x height weights (row by row) and the density scale.
WB_SIMD_DECLARE(void, piecewise_constant_pdf_n,
                (size_t n, const wb::Point2f* p, const float* weights, int width, int height, float density_scale, float* out))
