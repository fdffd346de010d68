// Axis-aligned bounding box.
#pragma once

#include "renderer/core/math.h"

namespace wb {

struct BoundingBox3f {
    Point3f min = Point3f::Constant(Infinity);
    Point3f max = Point3f::Constant(-Infinity);

    bool is_valid() const { return (max.array() >= min.array()).all(); }
    void expand_by(const Point3f& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void expand_by(const BoundingBox3f& b) {
        min = min.cwiseMin(b.min);
        max = max.cwiseMax(b.max);
    }
    bool contains(const Point3f& p) const {
        return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
    }
    Point3f center() const { return 0.5f * (min + max); }
    Vector3f extents() const { return max - min; }
};

}  // namespace wb
