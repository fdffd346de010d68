// Mitsuba's `constant` environment: the same radiance from every direction
// that leaves the scene. Sampled uniformly over the sphere of directions.
#pragma once

#include "renderer/emitters/emitter.h"

namespace wb {

class ConstantEmitter final : public Emitter {
public:
    // `scene_radius`: radius of a sphere bounding the scene, for power().
    ConstantEmitter(const Color3f& radiance, float scene_radius);

    Color3f eval(const EmitterQuery&) const override { return radiance_; }
    EmitterSample sample(EmitterQuery& q, const Point2f& u) const override;
    float pdf(const EmitterQuery&) const override { return Inv4Pi; }
    bool is_environment() const override { return true; }
    float power() const override;
    std::string to_string() const override;

private:
    Color3f radiance_;
    float scene_radius_;
};

}  // namespace wb
