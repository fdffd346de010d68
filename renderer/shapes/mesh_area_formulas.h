// Sampling a triangle mesh uniformly by area, written once over the lane
// type F (renderer/core/simd.h): mesh.cpp calls it with F = float (the
// renderer's one sample, and every hit's interpolation), mesh_area_kernels.cpp
// with the batch of each instruction set (the checks' batches of queries).
// The triangle's index: short_cdf_triangle below for up to ShortCdf
// triangles, else a binary search per query (TriangleMesh::triangle_of).
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/simd.h"

namespace wb::mesh_area {

using simd::Vec3;

// The area cdfs searched entry by entry (up to this many triangles).
constexpr size_t ShortCdf = 32;

// The triangle of the variate u for a short area cdf (cdf[k]: the share of
// triangles 0..k, the last 1): the number of entries at or below u, which
// upper_bound counts, found without branches and kept at the last triangle
// (u = 1 and past). An integral lane value.
template <class F>
F short_cdf_triangle(const F& u, const float* cdf, size_t size) {
    F above(0.0f);
    for (size_t k = 0; k < size; ++k) above = above + simd::select(!(u < F(cdf[k])), F(1.0f), F(0.0f));
    return simd::min(above, F(float(size - 1)));
}

// The variate u, which chose the triangle whose interval of the area cdf is
// [lo, hi), rescaled to [0, 1) within it and reused inside the triangle
// (a degenerate interval, which no u chooses but by rounding: 0).
template <class F>
F rescaled(const F& u, const F& lo, const F& hi) {
    const F width = hi - lo;
    const F safe_width = simd::select(width > F(0.0f), width, F(1.0f));
    const F within = simd::select(width > F(0.0f), (u - lo) / safe_width, F(0.0f));
    return simd::clamp(within, F(0.0f), F(OneMinusEpsilon));
}

// The point of barycentric (b1, b2) on the triangle (v0, v1, v2), summed as
// Eigen's (1 - b1 - b2) * v0 + b1 * v1 + b2 * v2 does, per coordinate left
// to right (the one-lane case gives the bits mesh.cpp's Eigen code gave).
template <class F>
Vec3<F> interpolate(const Vec3<F>& v0, const Vec3<F>& v1, const Vec3<F>& v2, const F& b1, const F& b2) {
    const F b0 = F(1.0f) - b1 - b2;
    return (b0 * v0 + b1 * v1) + b2 * v2;
}

}  // namespace wb::mesh_area
