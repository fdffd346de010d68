// The hemisphere domain's parameter of a point, and the split sphere's
// (make_hemisphere_domain, make_split_sphere_domain in domain.h: the sharp
// lobes of rough BSDFs), written once over the lane type D (double, or a
// batch of doubles: renderer/core/simd.h), so that the chi2's batched binning
// and to_param give the same bits. Only +, -, *, /, sqrt and comparisons;
// the charts (the inverse maps the integration evaluates) also sin and cos,
// glibc's for one lane and xsimd's in a batch (last bits apart).
#pragma once

#include "validation/stats/sphere_param.h"

#include <numbers>

namespace wb::stats {

// The chart: the centre's image a = a_re + i a_im in the unit disk, the
// width k of the radial warp, and sign = +1 (z >= 0) or -1 (z <= 0).
template <class D>
struct HemisphereChart {
    D a_re, a_im, k, sign;
};

// q = (x, y) / sqrt(1 + |z|) (equal-area onto the unit disk, no 0/0 at the
// pole), w = (q - a) / (1 - conj(a) q) (the Moebius map sending a to 0),
// p = (arg w / 2 pi, g(|w|^2)) with g(v) = v / (v + k) * (1 + k).
// The complex arithmetic is spelled as std::complex<double> evaluates it
// (GCC's (a c - b d, a d + b c); 1 - z as -z + 1; n / d as n conj(d) / |d|^2),
// so one lane is the bits of the std::complex code it replaced.
template <class D>
ParamLanes<D> hemisphere_param(const simd::Vec3<D>& x, const HemisphereChart<D>& h) {
    simd::Vec3<D> d;
    ParamLanes<D> out = unit_direction(x, d);
    const D z = h.sign * d.z;
    out.valid = out.valid && z >= D(0.0);
    const D scale = D(1.0) / simd::sqrt(D(1.0) + z);
    const D q_re = d.x * scale, q_im = d.y * scale;
    // conj(a) q, then its complement 1 - conj(a) q.
    const D aq_re = h.a_re * q_re + h.a_im * q_im, aq_im = h.a_re * q_im - h.a_im * q_re;
    const D den_re = D(1.0) - aq_re, den_im = -aq_im;
    const D num_re = q_re - h.a_re, num_im = q_im - h.a_im;
    // num conj(den) / |den|^2 (conj(den) = (den_re, aq_im)).
    const D den_norm = den_re * den_re + den_im * den_im;
    const D w_re = (num_re * den_re - num_im * aq_im) / den_norm;
    const D w_im = (num_re * aq_im + num_im * den_re) / den_norm;
    const D v = simd::min(w_re * w_re + w_im * w_im, D(1.0));
    out.p.x = simd::min(wrapped_azimuth(w_im, w_re) / D(2 * std::numbers::pi), D(1.0));
    out.p.y = simd::min(v / (v + h.k) * (D(1.0) + h.k), D(1.0));
    return out;
}

// Its inverse: with w = rho e^{i phi'}, v = rho^2, y = g(v), q = (w + a) / (1 + conj(a) w),
//   d omega = 2 dA_q            (equal-area map onto the unit disk, area pi vs 2 pi)
//   dA_q = |dq/dw|^2 dA_w,      dq/dw = (1 - |a|^2) / (1 + conj(a) w)^2
//   dA_w = (1/2) dv dphi' = pi (dv/dy) dx dy,
// and with t = y / (1 + k): v = k t / (1 - t), dv/dy = k / ((1 + k)(1 - t)^2).
template <class D>
ChartLanes<D> hemisphere_chart(const simd::Vec2<D>& p, const HemisphereChart<D>& h) {
    const D one(1.0), two_pi(2 * std::numbers::pi);
    const D t = p.y / (one + h.k);
    const D v = simd::clamp(h.k * t / (one - t), D(0.0), one);
    const D rho = simd::sqrt(v), phi = two_pi * p.x;
    const D w_re = rho * simd::cos(phi), w_im = rho * simd::sin(phi);
    // 1 + conj(a) w, and q = (w + a) conj(den) / |den|^2.
    const D den_re = one + (h.a_re * w_re + h.a_im * w_im), den_im = h.a_re * w_im - h.a_im * w_re;
    const D num_re = w_re + h.a_re, num_im = w_im + h.a_im;
    const D den_norm = den_re * den_re + den_im * den_im;
    const D q_re = (num_re * den_re + num_im * den_im) / den_norm;
    const D q_im = (num_im * den_re - num_re * den_im) / den_norm;
    const D dq_dw = (one - (h.a_re * h.a_re + h.a_im * h.a_im)) / den_norm;
    // z = 1 - |q|^2 = (1 - |a|^2)(1 - |w|^2) / |1 + conj(a) w|^2 (the Moebius
    // identity |1 + conj(a) w|^2 - |w + a|^2 = (1 - |a|^2)(1 - |w|^2)), free
    // of the cancellation of 1 - |q|^2 near the rim that a grazing centre
    // puts every point at.
    const D z = simd::max(D(0.0), dq_dw * (one - v));
    const D lateral = simd::sqrt(one + z);
    const D dv_dy = h.k / ((one + h.k) * (one - t) * (one - t));
    return {{q_re * lateral, q_im * lateral, h.sign * z}, two_pi * dq_dw * dq_dw * dv_dy};
}

// The constants of the upper chart where `up`, else the lower's.
template <class D>
HemisphereChart<D> chart_of_half(const decltype(D() < D())& up, const HemisphereChart<double>& upper,
                                 const HemisphereChart<double>& lower) {
    return {simd::select(up, D(upper.a_re), D(lower.a_re)), simd::select(up, D(upper.a_im), D(lower.a_im)),
            simd::select(up, D(upper.k), D(lower.k)), simd::select(up, D(upper.sign), D(lower.sign))};
}

// The split sphere: the upper chart's rows y / 2 for z >= 0, the lower
// chart's (y + 1) / 2 below. Each lane takes its hemisphere's constants, so
// a batch mixing both runs the formula once.
template <class D>
ParamLanes<D> split_sphere_param(const simd::Vec3<D>& x, const HemisphereChart<double>& upper,
                                 const HemisphereChart<double>& lower) {
    const auto up = x.z >= D(0.0);
    ParamLanes<D> out = hemisphere_param(x, chart_of_half<D>(up, upper, lower));
    out.p.y = simd::select(up, out.p.y / D(2.0), (out.p.y + D(1.0)) / D(2.0));
    return out;
}

// Its inverse: rows y < 1/2 are the upper chart's 2 y, the others the lower's
// 2 y - 1; J doubles.
template <class D>
ChartLanes<D> split_sphere_chart(const simd::Vec2<D>& p, const HemisphereChart<double>& upper,
                                 const HemisphereChart<double>& lower) {
    const auto up = p.y < D(0.5);
    const D y = simd::select(up, D(2.0) * p.y, D(2.0) * p.y - D(1.0));
    ChartLanes<D> c = hemisphere_chart(simd::Vec2<D>{p.x, y}, chart_of_half<D>(up, upper, lower));
    c.jacobian = c.jacobian * D(2.0);
    return c;
}

}  // namespace wb::stats
