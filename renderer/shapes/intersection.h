// Where a ray hits a surface.
#pragma once

#include "renderer/core/frame.h"

namespace wb {

class Shape;

struct Intersection {
    float t = Infinity;
    Point3f p{0, 0, 0};
    Frame shading;    // shading frame (interpolated normal when present)
    Frame geometric;  // geometric frame (true face normal)
    const Shape* shape = nullptr;

    Vector3f to_local(const Vector3f& d) const { return shading.to_local(d); }
    Vector3f to_world(const Vector3f& d) const { return shading.to_world(d); }
};

}  // namespace wb
