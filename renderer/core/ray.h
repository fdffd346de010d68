// A ray o + t d with a valid parameter interval [tmin, tmax].
#pragma once

#include "renderer/core/math.h"

namespace wb {

// Offset applied to secondary rays to avoid self-intersection (Nori's Epsilon).
inline constexpr float RayEpsilon = 1e-4f;

struct Ray3f {
    Point3f o{0, 0, 0};
    Vector3f d{0, 0, 1};
    float tmin = RayEpsilon;
    float tmax = Infinity;

    Ray3f() = default;
    Ray3f(const Point3f& o_, const Vector3f& d_, float tmin_ = RayEpsilon, float tmax_ = Infinity)
        : o(o_), d(d_), tmin(tmin_), tmax(tmax_) {}

    Point3f operator()(float t) const { return o + t * d; }
};

}  // namespace wb
