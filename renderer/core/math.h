// Basic numeric types shared by the whole renderer.
//
// Vectors, points and normals are Eigen column vectors of float. They are
// aliases rather than distinct classes: the renderer is small and the
// transform functions (transform.h) name what they apply to.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace wb {

using Vector2f = Eigen::Vector2f;
using Vector3f = Eigen::Vector3f;
using Vector4f = Eigen::Vector4f;
using Point2f = Eigen::Vector2f;
using Point3f = Eigen::Vector3f;
using Normal3f = Eigen::Vector3f;
using Point2i = Eigen::Vector2i;
using Vector2i = Eigen::Vector2i;
using Matrix3f = Eigen::Matrix3f;
using Matrix4f = Eigen::Matrix4f;

inline constexpr float Pi = 3.14159265358979323846f;
inline constexpr float InvPi = 0.31830988618379067154f;
inline constexpr float Inv2Pi = 0.15915494309189533577f;
inline constexpr float Inv4Pi = 0.07957747154594766788f;
inline constexpr float Infinity = std::numeric_limits<float>::infinity();
// Largest float strictly below 1: what a [0,1) variate may reach.
inline constexpr float OneMinusEpsilon = 0x1.fffffep-1f;

inline float deg_to_rad(float deg) { return deg * (Pi / 180.0f); }
inline float rad_to_deg(float rad) { return rad * (180.0f / Pi); }

inline float sqr(float x) { return x * x; }
inline double sqr(double x) { return x * x; }

// sqrt that treats tiny negative round-off as zero instead of returning NaN.
inline float safe_sqrt(float x) { return std::sqrt(std::max(x, 0.0f)); }
inline float safe_acos(float x) { return std::acos(std::clamp(x, -1.0f, 1.0f)); }
inline float safe_asin(float x) { return std::asin(std::clamp(x, -1.0f, 1.0f)); }

inline bool is_finite(const Vector3f& v) { return v.allFinite(); }

// Unit vector from spherical coordinates (theta from +z, phi from +x).
inline Vector3f spherical_direction(float theta, float phi) {
    const float sin_theta = std::sin(theta);
    return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), std::cos(theta)};
}

// Inverse of spherical_direction: (theta, phi) with phi in [0, 2 pi).
inline Point2f spherical_coordinates(const Vector3f& d) {
    float phi = std::atan2(d.y(), d.x());
    if (phi < 0) phi += 2 * Pi;
    return {safe_acos(d.z()), phi};
}

}  // namespace wb
