// Area light on a shape: uniform radiance leaving the front side (the side
// the shape's normal points to), as in Nori and Mitsuba.
#pragma once

#include "renderer/emitters/emitter.h"
#include "renderer/emitters/shape_sampling.h"

namespace wb {

class Shape;

class AreaEmitter final : public Emitter {
public:
    AreaEmitter(const Shape& shape, const Color3f& radiance);

    Color3f eval(const EmitterQuery& q) const override;
    EmitterSample sample(EmitterQuery& q, const Point2f& u) const override;
    float pdf(const EmitterQuery& q) const override;
    float power() const override;
    std::string to_string() const override;

    const Color3f& radiance() const { return radiance_; }

private:
    ShapeDirectionSampler directions_;
    Color3f radiance_;
};

}  // namespace wb
