// Orthonormal frame (s, t, n): converts between world and local shading
// coordinates, where the normal is +z. In local coordinates the usual
// trigonometric shortcuts below apply.
#pragma once

#include "renderer/core/math.h"

namespace wb {

// Builds s, t so that (s, t, n) is right-handed and orthonormal, without a
// branch on the sign of n.z (Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited", listing 3).
inline void coordinate_system(const Vector3f& n, Vector3f& s, Vector3f& t) {
    const float sign = std::copysign(1.0f, n.z());
    const float a = -1.0f / (sign + n.z());
    const float b = n.x() * n.y() * a;
    s = Vector3f(1.0f + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
    t = Vector3f(b, sign + n.y() * n.y() * a, -n.y());
}

struct Frame {
    Vector3f s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};

    Frame() = default;
    explicit Frame(const Vector3f& normal) : n(normal) { coordinate_system(n, s, t); }
    Frame(const Vector3f& s_, const Vector3f& t_, const Vector3f& n_) : s(s_), t(t_), n(n_) {}

    Vector3f to_local(const Vector3f& v) const { return {v.dot(s), v.dot(t), v.dot(n)}; }
    Vector3f to_world(const Vector3f& v) const { return s * v.x() + t * v.y() + n * v.z(); }

    static float cos_theta(const Vector3f& v) { return v.z(); }
    static float cos2_theta(const Vector3f& v) { return v.z() * v.z(); }
    static float sin2_theta(const Vector3f& v) { return std::max(0.0f, 1.0f - v.z() * v.z()); }
    static float sin_theta(const Vector3f& v) { return std::sqrt(sin2_theta(v)); }
    static float tan_theta(const Vector3f& v) { return sin_theta(v) / v.z(); }
    static float tan2_theta(const Vector3f& v) { return sin2_theta(v) / (v.z() * v.z()); }
    static float sin_phi(const Vector3f& v) {
        const float st = sin_theta(v);
        return st == 0.0f ? 0.0f : std::clamp(v.y() / st, -1.0f, 1.0f);
    }
    static float cos_phi(const Vector3f& v) {
        const float st = sin_theta(v);
        return st == 0.0f ? 1.0f : std::clamp(v.x() / st, -1.0f, 1.0f);
    }
};

}  // namespace wb
