// The warped sphere domain's parameter of a point (make_warped_sphere_domain
// in domain.h: the cone and phase-function charts), written once over the
// lane type D (double, or a batch of doubles: renderer/core/simd.h), so that
// the chi2's batched binning and WarpedSphereDomain::to_param give the same
// bits. Only +, -, *, /, sqrt and comparisons: every width rounds alike.
// The chart (the inverse map the integration evaluates) also takes sin and
// cos, glibc's for one lane and xsimd's in a batch (last bits apart).
#pragma once

#include "validation/stats/sphere_param.h"

#include <numbers>

namespace wb::stats {

// Centre c and the tangents s, t of an orthonormal frame around it; k is the
// width of the polar warp.
struct WarpedSphereFrame {
    simd::Vec3<double> c, s, t;
    double k = 1;
};

// p = (phi' / 2 pi, g(u)) with u = 1 - cos theta' = |d - c|^2 / 2 (which
// keeps its digits when d is close to c) and g(u) = u / (u + k) * (2 + k) / 2.
template <class D>
ParamLanes<D> warped_sphere_param(const simd::Vec3<D>& x, const WarpedSphereFrame& f) {
    simd::Vec3<D> d;
    ParamLanes<D> out = unit_direction(x, d);
    const D u = simd::clamp(simd::squared_norm(d - lanes_of<D>(f.c)) / D(2.0), D(0.0), D(2.0));
    const D phi = wrapped_azimuth(simd::dot(d, lanes_of<D>(f.t)), simd::dot(d, lanes_of<D>(f.s)));
    out.p.x = simd::min(phi / D(2 * std::numbers::pi), D(1.0));
    out.p.y = simd::min(u / (u + D(f.k)) * D(2 + f.k) / D(2.0), D(1.0));
    return out;
}

// Its inverse. d omega = du dphi', so J = 2 pi du/dy. With t = 2 y / (2 + k):
// u = k t / (1 - t), du/dy = 2 / (2 + k) * k / (1 - t)^2.
template <class D>
ChartLanes<D> warped_sphere_chart(const simd::Vec2<D>& p, const WarpedSphereFrame& f) {
    const D k(f.k), two_pi(2 * std::numbers::pi);
    const D t = D(2.0) * p.y / (D(2.0) + k);
    const D one_minus_t = D(1.0) - t;
    const D u = simd::clamp(k * t / one_minus_t, D(0.0), D(2.0));
    const D sin_theta = simd::sqrt(u * (D(2.0) - u)), phi = two_pi * p.x;
    const D cos_phi = simd::cos(phi), sin_phi = simd::sin(phi);
    const simd::Vec3<D> s = lanes_of<D>(f.s), tangent = lanes_of<D>(f.t), c = lanes_of<D>(f.c);
    const simd::Vec3<D> d = sin_theta * (cos_phi * s + sin_phi * tangent) + (D(1.0) - u) * c;
    const D du_dy = D(2.0) / (D(2.0) + k) * k / (one_minus_t * one_minus_t);
    return {d, two_pi * du_dy};
}

}  // namespace wb::stats
