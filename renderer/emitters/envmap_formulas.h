// The arithmetic of the environment map's lat-long mapping (envmap.h),
// written once over the lane type F (renderer/core/simd.h): envmap.cpp
// calls it with F = float (the renderer's one sample), envmap_kernels.cpp
// with the batch of each instruction set (the checks' batches).
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/simd.h"

#include <array>

namespace wb::envmap_formula {

using simd::Vec2;
using simd::Vec3;

// A linear map's 3 x 3 matrix, row by row.
using Linear = std::array<float, 9>;

// M v as Eigen computes it for a Matrix3f (each row's dot product summed
// x + (y + z), simd::dot), so that one lane keeps the bits it had.
template <class F>
Vec3<F> times(const Linear& m, const Vec3<F>& v) {
    auto row = [&](int i) { return Vec3<F>{F(m[3 * i]), F(m[3 * i + 1]), F(m[3 * i + 2])}; };
    return {simd::dot(row(0), v), simd::dot(row(1), v), simd::dot(row(2), v)};
}

// theta = pi v from +y, phi = 2 pi u from -z toward +x:
// d = (sin phi sin theta, cos theta, -cos phi sin theta) (Mitsuba 3's envmap).
template <class F>
Vec3<F> uv_to_direction(const Vec2<F>& uv) {
    const F theta = uv.y * F(Pi), phi = uv.x * F(2.0f * Pi);
    const F sin_theta = simd::sin(theta);
    return {simd::sin(phi) * sin_theta, simd::cos(theta), -simd::cos(phi) * sin_theta};
}

// Its inverse, uv = (atan2(d.x, -d.z) / 2 pi, acos(d.y) / pi). Exactly at
// a pole Dr.Jit's atan2(0, -0) is 0 (std::atan2 gives pi): the pole's row
// is interpolated at u = 0, as Mitsuba does.
template <class F>
Vec2<F> direction_to_uv(const Vec3<F>& d) {
    const auto pole = d.x == F(0.0f) && d.z == F(0.0f);
    const F u = simd::select(pole, F(0.0f), simd::atan2(d.x, -d.z) * F(Inv2Pi));
    return {u, simd::acos(simd::clamp(d.y, F(-1.0f), F(1.0f))) * F(InvPi)};
}

// sin(theta) of a unit direction of the emitter's frame, kept away from 0
// as Mitsuba keeps it (max(sin theta, epsilon)).
template <class F>
F sin_theta(const Vec3<F>& local) {
    return simd::max(simd::sqrt(local.x * local.x + local.z * local.z), F(0x1p-24f));
}

// Where a direction of the world lands on the image: its uv and the sin
// theta its density divides by (pdf() and eval() of a query).
template <class F>
struct ImagePoint {
    Vec2<F> uv;
    F sin_theta;
};

template <class F>
ImagePoint<F> image_point(const Linear& from_world, const Vec3<F>& wi) {
    const Vec3<F> local = simd::normalized(times(from_world, wi));
    return {direction_to_uv(local), sin_theta(local)};
}

// The direction sample() returns for the distribution's point s (its unit
// square, u_offset from the image's u), and where a ray along it lands, so
// that the density and radiance are those pdf() and eval() give it.
template <class F>
struct SampledDirection {
    Vec3<F> wi;
    ImagePoint<F> at;
};

template <class F>
SampledDirection<F> sampled_direction(const Vec2<F>& s, float u_offset, const Linear& to_world, const Linear& from_world) {
    const Vec3<F> wi = simd::normalized(times(to_world, uv_to_direction(Vec2<F>{s.x + F(u_offset), s.y})));
    return {wi, image_point(from_world, wi)};
}

// Mitsuba's bilinear lookup, times scale: column x's texel sits at
// u = (x + 1/2) / W (periodic), row y's at v = y / (H - 1) (clamped), so
// x = u W - 1/2 and y = v (H - 1) between them. texel(x, y) is the RGB of
// the texel at the lanes' integral x and y.
template <class F, class Texel>
Vec3<F> bilinear_lookup(const Vec2<F>& uv, int width, int height, float scale, Texel&& texel) {
    const F columns = F(float(width)), last_column = F(float(width - 1)), last_row = F(float(height - 1));
    const F u = uv.x - simd::floor(uv.x), v = simd::clamp(uv.y, F(0.0f), F(1.0f));
    const F px = u * columns - F(0.5f), py = v * last_row;
    const F fx = simd::floor(px), fy = simd::floor(py);
    const F wx = px - fx, wy = py - fy;
    // fx is in [-1, W - 1] (u in [0, 1]): column -1 is the last one.
    const F x0 = simd::select(fx < F(0.0f), last_column, simd::min(fx, last_column));
    const F x1 = simd::select(x0 + F(1.0f) == columns, F(0.0f), x0 + F(1.0f));
    const F y0 = simd::clamp(fy, F(0.0f), last_row), y1 = simd::min(y0 + F(1.0f), last_row);
    const auto lerp = [](const F& t, const Vec3<F>& a, const Vec3<F>& b) { return (F(1.0f) - t) * a + t * b; };
    return F(scale) * lerp(wy, lerp(wx, texel(x0, y0), texel(x1, y0)), lerp(wx, texel(x0, y1), texel(x1, y1)));
}

}  // namespace wb::envmap_formula
