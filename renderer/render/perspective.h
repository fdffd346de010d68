// Pinhole perspective camera with Mitsuba's parameters (fov and fov_axis,
// near_clip, far_clip, to_world).
#pragma once

#include "renderer/render/camera.h"

namespace wb {

struct PerspectiveParameters {
    Vector2i resolution{768, 576};
    // Horizontal; camera.cpp derives Mitsuba's default from a 50 mm lens on a
    // 36 x 24 mm film along the diagonal (38.1848 for 768 x 576).
    float fov_x_degrees = 38.1848f;
    float near_clip = 1e-2f;
    float far_clip = 1e4f;
    Transform to_world;
};

// Converts a field of view measured along `axis` into the horizontal one,
// for an image of aspect ratio width / height (Mitsuba's rules: `smaller`
// and `larger` pick x or y by the aspect; `diagonal` spans the image diagonal).
float horizontal_fov(float fov_degrees, FovAxis axis, float aspect);

class PerspectiveCamera final : public Camera {
public:
    PerspectiveCamera(const PerspectiveParameters& params, std::unique_ptr<ReconstructionFilter> filter);

    Ray3f generate_ray(const Point2f& film) const override;
    std::string to_string() const override;

    float fov_x_degrees() const { return params_.fov_x_degrees; }
    const Transform& to_world() const { return params_.to_world; }

private:
    PerspectiveParameters params_;
    // Camera-space direction (x, y, 1) through the film corners: x runs from
    // +tan_x at the left edge to -tan_x at the right, y from +tan_y (top) down.
    float tan_half_x_, tan_half_y_;
    Point3f origin_;  // the camera position in world space
};

}  // namespace wb
