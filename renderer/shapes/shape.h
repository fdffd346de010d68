// Shapes: what Embree intersects and what emitters will sample. A shape owns
// its geometry; the scene attaches a BSDF and, for area lights, an emitter.
#pragma once

#include "renderer/core/bbox.h"
#include "renderer/core/color.h"
#include "renderer/core/ray.h"
#include "renderer/scene/scene_node.h"
#include "renderer/shapes/intersection.h"

#include <embree3/rtcore.h>

#include <memory>
#include <optional>
#include <string>

namespace wb {

class BSDF;
class Emitter;

// A point on a surface drawn by Shape::sample_position.
struct PositionSample {
    Point3f p{0, 0, 0};
    Normal3f n{0, 0, 1};
    float pdf = 0.0f;  // per unit area
};

// What the scene file says about an area light on this shape; the emitter
// object itself is built by the light-transport code.
struct AreaEmitterDescription {
    Color3f radiance = Color3f::Zero();
    std::shared_ptr<const SceneNode> node;
};

class Shape {
public:
    virtual ~Shape() = default;

    virtual BoundingBox3f bbox() const = 0;
    virtual float area() const = 0;
    // A point distributed uniformly by area, from a uniform 2D variate.
    virtual PositionSample sample_position(const Point2f& u) const = 0;
    float pdf_position() const { return 1.0f / area(); }

    // A committed Embree geometry for this shape (the accelerator owns it).
    virtual RTCGeometry create_embree_geometry(RTCDevice device) const = 0;
    // Completes a hit Embree reported on primitive `prim` at distance t,
    // with Embree's barycentric (u, v).
    virtual void fill_intersection(const Ray3f& ray, float t, uint32_t prim, const Point2f& barycentric,
                                   Intersection& its) const = 0;
    virtual std::string to_string() const = 0;

    const BSDF* bsdf() const { return bsdf_; }
    void set_bsdf(const BSDF* bsdf) { bsdf_ = bsdf; }
    const Emitter* emitter() const { return emitter_; }
    void set_emitter(const Emitter* emitter) { emitter_ = emitter; }
    const std::optional<AreaEmitterDescription>& area_emitter() const { return area_emitter_; }
    void set_area_emitter(AreaEmitterDescription description) { area_emitter_ = std::move(description); }

private:
    const BSDF* bsdf_ = nullptr;
    const Emitter* emitter_ = nullptr;
    std::optional<AreaEmitterDescription> area_emitter_;
};

}  // namespace wb
