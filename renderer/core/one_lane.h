// Conversions between the renderer's vectors and the one-lane vectors of the
// formulas written over the lane type (renderer/core/simd.h), for the
// one-sample paths. Not included by the kernel files: a float instantiation
// compiled there with AVX flags could be the copy the linker keeps
// (renderer/core/simd_target.h).
#pragma once

#include "renderer/core/color.h"
#include "renderer/core/math.h"
#include "renderer/core/simd.h"

namespace wb::simd {

inline Vec3<float> one_lane(const Vector3f& v) { return {v.x(), v.y(), v.z()}; }
inline Vec2<float> one_lane(const Point2f& u) { return {u.x(), u.y()}; }
inline Vec3<float> one_lane(const Color3f& c) { return {c.x(), c.y(), c.z()}; }
inline Vector3f eigen_vector(const Vec3<float>& v) { return {v.x, v.y, v.z}; }
inline Point2f eigen_point(const Vec2<float>& v) { return {v.x, v.y}; }

}  // namespace wb::simd
