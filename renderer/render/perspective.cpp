#include "renderer/render/perspective.h"

namespace wb {

float horizontal_fov(float fov_degrees, FovAxis axis, float aspect) {
    if (axis == FovAxis::Smaller) axis = aspect > 1.0f ? FovAxis::Y : FovAxis::X;
    if (axis == FovAxis::Larger) axis = aspect > 1.0f ? FovAxis::X : FovAxis::Y;
    const float tan_half = std::tan(0.5f * deg_to_rad(fov_degrees));
    switch (axis) {
        // tan(fov_x / 2) = aspect tan(fov_y / 2)
        case FovAxis::Y: return rad_to_deg(2.0f * std::atan(tan_half * aspect));
        // The diagonal of the image plane at z = 1 is 2 tan(fov_d / 2); its
        // horizontal side is diagonal / sqrt(1 + 1 / aspect^2).
        case FovAxis::Diagonal: return rad_to_deg(2.0f * std::atan(tan_half / std::sqrt(1.0f + 1.0f / sqr(aspect))));
        default: return fov_degrees;
    }
}

PerspectiveCamera::PerspectiveCamera(const PerspectiveParameters& params, std::unique_ptr<ReconstructionFilter> filter)
    : params_(params) {
    resolution_ = params.resolution;
    filter_ = std::move(filter);
    const float aspect = static_cast<float>(resolution_.x()) / static_cast<float>(resolution_.y());
    tan_half_x_ = std::tan(0.5f * deg_to_rad(params.fov_x_degrees));
    tan_half_y_ = tan_half_x_ / aspect;
    origin_ = params.to_world.apply_point(Point3f(0, 0, 0));
}

Ray3f PerspectiveCamera::generate_ray(const Point2f& film) const {
    // Film position in [0, 1]^2, (0, 0) top-left. Image x runs toward
    // camera-space -x and image y toward -y (the Mitsuba/Nori convention).
    const float sx = film.x() / static_cast<float>(resolution_.x());
    const float sy = film.y() / static_cast<float>(resolution_.y());
    const Vector3f d_camera((1.0f - 2.0f * sx) * tan_half_x_, (1.0f - 2.0f * sy) * tan_half_y_, 1.0f);
    const Vector3f d_unit = d_camera.normalized();

    // Clip planes are at camera-space z = near and z = far; measured along
    // the world ray, which to_world may scale.
    const Vector3f d_world = params_.to_world.apply_vector(d_unit);
    const float length = d_world.norm();
    const float z = d_unit.z();
    return Ray3f(origin_, d_world / length, params_.near_clip / z * length,
                 params_.far_clip / z * length);
}

std::string PerspectiveCamera::to_string() const {
    return fmt::format("PerspectiveCamera[{}x{}, fov_x {} deg, clip [{}, {}]]", resolution_.x(), resolution_.y(),
                       params_.fov_x_degrees, params_.near_clip, params_.far_clip);
}

}  // namespace wb
