// The sphere domain's parameter of a point, written once over the lane type
// D (double, or a batch of doubles: renderer/core/simd.h), so that binning a
// million samples in batches and SphereDomain::to_param give the same bits;
// and its chart, whose sin and cos are glibc's for one lane and xsimd's in
// a batch (last bits apart).
#pragma once

#include "renderer/core/simd.h"
#include "validation/stats/azimuth.h"

#include <Eigen/Core>

#include <numbers>
#include <optional>

namespace wb::stats {

// Float samplers produce unit vectors to about 1e-6; a larger deviation means
// the sample is not on the sphere.
inline constexpr double UnitLengthTolerance = 1e-4;

template <class D>
struct ParamLanes {
    simd::Vec2<D> p;
    decltype(D() < D()) valid;  // false: not a point of the domain
};

// A constant of a chart (its centre, its frame) in every lane.
template <class D>
simd::Vec3<D> lanes_of(const simd::Vec3<double>& v) {
    return {D(v.x), D(v.y), D(v.z)};
}

// The one-lane case, for a domain's to_param.
inline simd::Vec3<double> one_lane(const Eigen::Vector3d& x) { return {x.x(), x.y(), x.z()}; }
inline simd::Vec2<double> one_lane(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }
inline std::optional<Eigen::Vector2d> param_or_nothing(const ParamLanes<double>& p) {
    if (!p.valid) return std::nullopt;
    return Eigen::Vector2d(p.p.x, p.p.y);
}

// A chart's point for a parameter, and |det d point / d p| there (Chart in
// domain.h, for lanes).
template <class D>
struct ChartLanes {
    simd::Vec3<D> point;
    D jacobian;
};

// The unit direction x / |x|, valid when |x| = 1 within UnitLengthTolerance.
template <class D>
ParamLanes<D> unit_direction(const simd::Vec3<D>& x, simd::Vec3<D>& d) {
    const D length = simd::sqrt(simd::squared_norm(x));
    d = x / length;
    return {{D(0.0), D(0.0)}, simd::abs(length - D(1.0)) <= D(UnitLengthTolerance)};
}

// p = (phi / 2 pi, (cos theta + 1) / 2); d omega = d(cos theta) dphi = 4 pi dp.
// The azimuth of x is that of x / |x|: only z is divided by the length.
template <class D>
ParamLanes<D> sphere_param(const simd::Vec3<D>& x) {
    const D length = simd::sqrt(simd::squared_norm(x));
    ParamLanes<D> out{{D(0.0), D(0.0)}, simd::abs(length - D(1.0)) <= D(UnitLengthTolerance)};
    out.p.x = simd::min(wrapped_azimuth(x.y, x.x) * D(0.5 / std::numbers::pi), D(1.0));
    out.p.y = simd::clamp((x.z / length + D(1.0)) * D(0.5), D(0.0), D(1.0));
    return out;
}

// Its inverse: z = 2 p.y - 1, phi = 2 pi p.x; J = 4 pi.
template <class D>
ChartLanes<D> sphere_chart(const simd::Vec2<D>& p) {
    const D z = D(2.0) * p.y - D(1.0), phi = D(2 * std::numbers::pi) * p.x;
    const D r = simd::sqrt(simd::max(D(0.0), D(1.0) - z * z));
    return {{r * simd::cos(phi), r * simd::sin(phi), z}, D(4 * std::numbers::pi)};
}

}  // namespace wb::stats
