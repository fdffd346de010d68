// The formulas of the warps that run in SIMD batches, written once over the
// lane type F (float, or a batch of floats: renderer/core/simd.h). warps.cpp
// calls them with F = float (the renderer's path), warp_kernels.cpp with the
// batch of each instruction set (the checks' path).
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/simd.h"

namespace wb::warp::formula {

using simd::Vec2;
using simd::Vec3;

// Unit vector with the given cos(theta) and phi = 2 pi v around +z.
template <class F>
Vec3<F> direction_from_z(const F& z, const F& v) {
    const F r = simd::safe_sqrt(F(1.0f) - z * z);
    const F phi = F(2.0f * Pi) * v;
    return {r * simd::cos(phi), r * simd::sin(phi), z};
}

// Archimedes: z is uniform on [-1, 1] for a uniform sphere.
template <class F>
Vec3<F> square_to_uniform_sphere(const Vec2<F>& u) {
    return direction_from_z(F(1.0f) - F(2.0f) * u.x, u.y);
}

// Shirley and Chiu 1997: squares of [-1,1]^2 map to rings, wedges to
// sectors. The wedge's ratio has the larger coordinate as denominator, which
// is zero only at the centre, itself mapped to the centre.
template <class F>
Vec2<F> square_to_concentric_disk(const Vec2<F>& u) {
    constexpr float PiOver4 = 0.25f * Pi;
    const F ox = F(2.0f) * u.x - F(1.0f), oy = F(2.0f) * u.y - F(1.0f);
    const auto wide = simd::abs(ox) > simd::abs(oy);
    const F r = simd::select(wide, ox, oy);
    const F theta = simd::select(wide, F(PiOver4) * (oy / ox), F(2.0f * PiOver4) - F(PiOver4) * (ox / oy));
    const auto centre = ox == F(0.0f) && oy == F(0.0f);
    return {simd::select(centre, F(0.0f), r * simd::cos(theta)), simd::select(centre, F(0.0f), r * simd::sin(theta))};
}

// Malley's method: lift a uniform disk sample to the hemisphere.
template <class F>
Vec3<F> square_to_cosine_hemisphere(const Vec2<F>& u) {
    const Vec2<F> d = square_to_concentric_disk(u);
    return {d.x, d.y, simd::safe_sqrt(F(1.0f) - (d.x * d.x + d.y * d.y))};
}

// pbrt-v3, sec. 13.6.5: b0 = 1 - sqrt(u0) has density 2 (1 - b0); b1 is
// then uniform on [0, 1 - b0]. The barycentric (b0, b1) of a uniform point.
template <class F>
Vec2<F> square_to_uniform_triangle(const Vec2<F>& u) {
    const F su = simd::sqrt(u.x);
    return {F(1.0f) - su, u.y * su};
}

// Within interval `index` (of `count`, each 1 / count wide) of a piecewise-
// constant density whose CDF rises from cdf_lo to cdf_hi across it, the
// point where the CDF reaches u: the CDF is linear there, so
// x = (index + (u - cdf_lo) / (cdf_hi - cdf_lo)) / count (pbrt-v3, eq. 13.5).
template <class F>
F piecewise_constant_point(const F& u, const F& cdf_lo, const F& cdf_hi, const F& index, float inv_count) {
    const F t = (u - cdf_lo) / (cdf_hi - cdf_lo);
    return (index + t) * F(inv_count);
}

// Its density on the unit square: the cell's weight over the mean weight,
// weight * (width * height / total).
template <class F>
F piecewise_constant_density(const F& weight, float density_scale) {
    return weight * F(density_scale);
}

// The cell of x in [0, 1] among `count` cells of width 1 / count, as an
// integral lane value: floor(x count), the last cell's right edge (x = 1)
// kept in it.
template <class F>
F piecewise_constant_cell(const F& x, int count) {
    return simd::clamp(simd::floor(x * F(float(count))), F(0.0f), F(float(count - 1)));
}

// The density at p: its cell's (weight(column, row)) inside [0, 1]^2, 0
// outside (and for NaN, whose cell is looked up at 0).
template <class F, class Weight>
F piecewise_constant_pdf(const Vec2<F>& p, int width, int height, float density_scale, Weight&& weight) {
    const auto inside = p.x >= F(0.0f) && p.x <= F(1.0f) && p.y >= F(0.0f) && p.y <= F(1.0f);
    const F x = simd::select(inside, p.x, F(0.0f)), y = simd::select(inside, p.y, F(0.0f));
    const F w = weight(piecewise_constant_cell(x, width), piecewise_constant_cell(y, height));
    return simd::select(inside, piecewise_constant_density(w, density_scale), F(0.0f));
}

}  // namespace wb::warp::formula
