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

}  // namespace wb::warp::formula
