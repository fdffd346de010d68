// Orbit camera for the explorer: drag to rotate (arcball-style, about the
// view's horizontal and vertical axes), wheel to zoom.
#pragma once

#include <Eigen/Geometry>

namespace wb::gui {

class OrbitCamera {
public:
    // Looks straight down on the z = 0 plane (planar domains) or obliquely
    // at the sphere.
    void reset(bool planar, const Eigen::Vector3f& target = Eigen::Vector3f::Zero());
    void drag(float dx_pixels, float dy_pixels);
    void zoom(float wheel_steps);
    Eigen::Matrix4f view_projection(float aspect) const;

private:
    Eigen::Quaternionf rotation_ = Eigen::Quaternionf::Identity();
    float distance_ = 3.5f;
    Eigen::Vector3f target_ = Eigen::Vector3f::Zero();
};

}  // namespace wb::gui
