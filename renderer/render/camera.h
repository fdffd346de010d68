// Cameras. Convention shared by Nori and Mitsuba: in camera space the camera
// looks down +z with +y up, and image x runs toward camera-space -x (so the
// image is not mirrored for a right-handed world).
#pragma once

#include "renderer/core/ray.h"
#include "renderer/core/transform.h"
#include "renderer/render/filter.h"

#include <memory>

namespace wb {

enum class FovAxis { X, Y, Diagonal, Smaller, Larger };

class Camera {
public:
    virtual ~Camera() = default;
    const Vector2i& resolution() const { return resolution_; }
    const ReconstructionFilter& filter() const { return *filter_; }

    // Primary ray through continuous film position `film` in pixels
    // ((0,0) = top-left corner of the image, (w,h) = bottom-right).
    virtual Ray3f generate_ray(const Point2f& film) const = 0;
    virtual std::string to_string() const = 0;

protected:
    Vector2i resolution_{1, 1};
    std::unique_ptr<ReconstructionFilter> filter_;
};

std::unique_ptr<Camera> create_camera(const SceneNode& node);

}  // namespace wb
