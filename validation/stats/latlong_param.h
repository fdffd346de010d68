// The lat-long domain's parameter of a direction (latlong_domain.h), written
// once over the lane type D (double, or a batch of doubles:
// renderer/core/simd.h), so that the chi2's batched binning and
// LatLongDomain::to_param give the same bits: only +, -, *, /, sqrt and
// comparisons (the azimuth's and the polar angle's atan series,
// azimuth.h, arc_cosine.h), no glibc or xsimd transcendental function,
// whose last bits would differ between the widths.
#pragma once

#include "validation/stats/arc_cosine.h"
#include "validation/stats/azimuth.h"
#include "validation/stats/sphere_param.h"

#include <array>
#include <cmath>
#include <numbers>

namespace wb::stats {

// An increasing piecewise-linear map of [0, 1] onto itself through the knots
// (p_k, x_k), k < count: 2 knots (the identity) or 4 (a focus rectangle).
struct PiecewiseKnots {
    static constexpr int MaxKnots = 4;
    std::array<double, MaxKnots> p{}, x{};
    int count = 0;
};

// The map's inverse at t, clamped to [0, 1]: on the piece k whose interior
// knot x_k is the last one <= t (std::upper_bound over x_1 .. x_{count-2}),
// p = p_k + (t - x_k) (p_{k+1} - p_k) / (x_{k+1} - x_k).
template <class D>
D piecewise_inverse(const D& t, const PiecewiseKnots& m) {
    D p0(m.p[0]), x0(m.x[0]), dp(m.p[1] - m.p[0]), dx(m.x[1] - m.x[0]);
    for (int k = 1; k + 1 < m.count; ++k) {
        const auto on = D(m.x[k]) <= t;
        p0 = simd::select(on, D(m.p[k]), p0);
        x0 = simd::select(on, D(m.x[k]), x0);
        dp = simd::select(on, D(m.p[k + 1] - m.p[k]), dp);
        dx = simd::select(on, D(m.x[k + 1] - m.x[k]), dx);
    }
    return simd::clamp(p0 + (t - x0) * dp / dx, D(0.0), D(1.0));
}

// u = atan2(x, -z) / 2 pi wrapped to [0, 1), v = acos(y) / pi (Mitsuba's
// envmap frame), then each through its map's inverse. wrapped_azimuth takes
// +0 and -0 alike (atan2(0, +-0) is 0 or pi in glibc, 0 here, as at the
// pole of envmap_formula::direction_to_uv).
template <class D>
ParamLanes<D> latlong_param(const simd::Vec3<D>& x, const PiecewiseKnots& u_map, const PiecewiseKnots& v_map) {
    simd::Vec3<D> d;
    ParamLanes<D> out = unit_direction(x, d);
    const D u = wrapped_azimuth(d.x, -d.z) / D(2 * std::numbers::pi);
    const D v = arc_cosine(simd::clamp(d.y, D(-1.0), D(1.0))) / D(std::numbers::pi);
    out.p = {piecewise_inverse(simd::min(u, D(1.0)), u_map), piecewise_inverse(v, v_map)};
    return out;
}

}  // namespace wb::stats
