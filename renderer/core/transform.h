// Homogeneous 4x4 transform with its inverse kept alongside.
//
// Composition follows Mitsuba and Nori: in a <transform> block every new
// element is applied after the previous ones, i.e. M = element * M.
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/ray.h"

namespace wb {

class Transform {
public:
    Transform() : m_(Matrix4f::Identity()), inv_(Matrix4f::Identity()) {}
    explicit Transform(const Matrix4f& m);
    Transform(const Matrix4f& m, const Matrix4f& inv) : m_(m), inv_(inv) {}

    static Transform translate(const Vector3f& t);
    static Transform scale(const Vector3f& s);
    static Transform rotate(const Vector3f& axis, float angle_degrees);
    // Mitsuba 3's rotation (dr::rotate, as its <rotate> uses it): Rodrigues'
    // c I + (1 - c) a a^T + s [a]x with the axis a exactly as given, *not*
    // normalised, so a non-unit axis also scales and shears. Equal to
    // rotate() for a unit axis. (Nori normalises: use rotate() there.)
    static Transform rotate_unnormalized_axis(const Vector3f& axis, float angle_degrees);
    // Camera-style frame at `origin` looking at `target`: local +z maps to
    // the viewing direction, +y to (the orthogonalised) `up`, +x to up x dir.
    static Transform look_at(const Point3f& origin, const Point3f& target, const Vector3f& up);

    const Matrix4f& matrix() const { return m_; }
    const Matrix4f& inverse_matrix() const { return inv_; }
    Transform inverse() const { return Transform(inv_, m_); }

    // this * other: applies `other` first.
    Transform operator*(const Transform& other) const {
        return Transform(m_ * other.m_, other.inv_ * inv_);
    }
    // Appends `next` so that it is applied after this transform.
    Transform then(const Transform& next) const { return next * *this; }

    Point3f apply_point(const Point3f& p) const {
        const Vector4f r = m_ * Vector4f(p.x(), p.y(), p.z(), 1.0f);
        return r.head<3>() / r.w();
    }
    Vector3f apply_vector(const Vector3f& v) const { return m_.topLeftCorner<3, 3>() * v; }
    // Normals transform with the inverse transpose.
    Normal3f apply_normal(const Normal3f& n) const { return inv_.topLeftCorner<3, 3>().transpose() * n; }
    Ray3f apply(const Ray3f& r) const { return Ray3f(apply_point(r.o), apply_vector(r.d), r.tmin, r.tmax); }

    bool flips_handedness() const { return m_.topLeftCorner<3, 3>().determinant() < 0; }

private:
    Matrix4f m_, inv_;
};

}  // namespace wb
