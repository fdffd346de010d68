// Analytic disk, Mitsuba's `disk`: the unit disk x^2 + y^2 <= 1 in the
// plane z = 0, placed by to_world (any affine map, so a non-uniform scale
// gives an ellipse), intersected exactly through an Embree user geometry.
// Its normal is to_world's inverse transpose applied to +z, as in Mitsuba
// (a mirroring to_world does not turn it around); flip_normals reverses it.
#pragma once

#include "renderer/core/transform.h"
#include "renderer/shapes/shape.h"

namespace wb {

class Disk final : public Shape {
public:
    // Throws std::invalid_argument when to_world squashes the disk to a
    // segment or a point (zero area).
    Disk(const Transform& to_world, bool flip_normals);

    const Point3f& center() const { return center_; }
    const Normal3f& normal() const { return normal_; }

    BoundingBox3f bbox() const override;
    float area() const override { return area_; }
    PositionSample sample_position(const Point2f& u) const override;
    RTCGeometry create_embree_geometry(RTCDevice device) const override;
    void fill_intersection(const Ray3f& ray, float t, uint32_t prim, const Point2f& barycentric,
                           Intersection& its) const override;
    std::string to_string() const override;

    // Nearest t in (tmin, tmax) where o + t d meets the disk, if any.
    std::optional<float> intersect(const Point3f& o, const Vector3f& d, float tmin, float tmax) const;

private:
    Transform to_world_;
    Point3f center_;
    Vector3f u_, v_;   // images of the local x and y axes (the ellipse's conjugate semi-axes)
    Normal3f normal_;  // unit, already flipped when flip_normals
    float area_;
};

}  // namespace wb
