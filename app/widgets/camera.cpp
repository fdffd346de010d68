#include "app/widgets/camera.h"

#include <algorithm>
#include <cmath>

namespace wb::gui {

namespace {

Eigen::Matrix4f perspective(float fov_y_rad, float aspect, float near, float far) {
    const float f = 1.0f / std::tan(fov_y_rad / 2);
    Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (far + near) / (near - far);
    m(2, 3) = 2 * far * near / (near - far);
    m(3, 2) = -1;
    return m;
}

}  // namespace

void OrbitCamera::reset(bool planar, const Eigen::Vector3f& target) {
    target_ = target;
    if (planar) {
        rotation_ = Eigen::Quaternionf::Identity();
        distance_ = 3.6f;
    } else {
        // Tilted so that +z points up on screen and the horizon is visible.
        rotation_ = Eigen::Quaternionf(Eigen::AngleAxisf(-1.25f, Eigen::Vector3f::UnitX())) *
                    Eigen::Quaternionf(Eigen::AngleAxisf(-0.5f, Eigen::Vector3f::UnitZ()));
        distance_ = 4.6f;
    }
}

void OrbitCamera::drag(float dx, float dy) {
    const float speed = 0.008f;
    const Eigen::Quaternionf yaw(Eigen::AngleAxisf(dx * speed, Eigen::Vector3f::UnitY()));
    const Eigen::Quaternionf pitch(Eigen::AngleAxisf(dy * speed, Eigen::Vector3f::UnitX()));
    rotation_ = (yaw * pitch * rotation_).normalized();
}

void OrbitCamera::zoom(float steps) { distance_ = std::clamp(distance_ * std::pow(0.9f, steps), 0.5f, 20.0f); }

Eigen::Matrix4f OrbitCamera::view_projection(float aspect) const {
    Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
    view.block<3, 3>(0, 0) = rotation_.toRotationMatrix();
    view.block<3, 1>(0, 3) = -(rotation_ * target_) - Eigen::Vector3f(0, 0, distance_);
    return perspective(0.6f, aspect, 0.05f, 100.0f) * view;
}

}  // namespace wb::gui
