#include "renderer/core/transform.h"

#include <Eigen/LU>

namespace wb {

Transform::Transform(const Matrix4f& m) : m_(m), inv_(m.inverse()) {}

Transform Transform::translate(const Vector3f& t) {
    Matrix4f m = Matrix4f::Identity(), inv = Matrix4f::Identity();
    m.topRightCorner<3, 1>() = t;
    inv.topRightCorner<3, 1>() = -t;
    return Transform(m, inv);
}

Transform Transform::scale(const Vector3f& s) {
    Matrix4f m = Matrix4f::Identity(), inv = Matrix4f::Identity();
    m.diagonal().head<3>() = s;
    inv.diagonal().head<3>() = s.cwiseInverse();
    return Transform(m, inv);
}

Transform Transform::rotate(const Vector3f& axis, float angle_degrees) {
    Matrix4f m = Matrix4f::Identity();
    m.topLeftCorner<3, 3>() = Eigen::AngleAxisf(deg_to_rad(angle_degrees), axis.normalized()).toRotationMatrix();
    // A rotation's inverse is its transpose.
    return Transform(m, m.transpose());
}

Transform Transform::rotate_unnormalized_axis(const Vector3f& a, float angle_degrees) {
    const float theta = deg_to_rad(angle_degrees);
    const float c = std::cos(theta), s = std::sin(theta);
    Matrix3f cross;
    cross << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    Matrix4f m = Matrix4f::Identity();
    m.topLeftCorner<3, 3>() = c * Matrix3f::Identity() + (1.0f - c) * a * a.transpose() + s * cross;
    return Transform(m);
}

Transform Transform::look_at(const Point3f& origin, const Point3f& target, const Vector3f& up) {
    const Vector3f dir = (target - origin).normalized();
    const Vector3f left = up.normalized().cross(dir).normalized();
    const Vector3f new_up = dir.cross(left);
    Matrix4f m = Matrix4f::Identity();
    m.col(0).head<3>() = left;
    m.col(1).head<3>() = new_up;
    m.col(2).head<3>() = dir;
    m.col(3).head<3>() = origin;
    return Transform(m);
}

}  // namespace wb
