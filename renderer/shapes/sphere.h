// Analytic sphere, intersected exactly through an Embree user geometry (a
// tessellated sphere would not match Mitsuba's normals or silhouette).
#pragma once

#include "renderer/shapes/shape.h"

namespace wb {

class Sphere final : public Shape {
public:
    Sphere(const Point3f& center, float radius, bool flip_normals);

    const Point3f& center() const { return center_; }
    float radius() const { return radius_; }
    // Whether the normals point inward (then an area light emits inward).
    bool flip_normals() const { return flip_normals_; }

    BoundingBox3f bbox() const override;
    float area() const override { return 4.0f * Pi * radius_ * radius_; }
    PositionSample sample_position(const Point2f& u) const override;
    RTCGeometry create_embree_geometry(RTCDevice device) const override;
    void fill_intersection(const Ray3f& ray, float t, uint32_t prim, const Point2f& barycentric,
                           Intersection& its) const override;
    std::string to_string() const override;

    // Nearest t in (tmin, tmax) where o + t d meets the sphere, if any.
    std::optional<float> intersect(const Point3f& o, const Vector3f& d, float tmin, float tmax) const;

private:
    // Unit outward (or flipped) normal at a point on the surface, and that point.
    PositionSample surface_point(const Vector3f& direction_from_center) const;

    Point3f center_;
    float radius_;
    bool flip_normals_;
};

}  // namespace wb
