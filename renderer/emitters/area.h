// Area light on a shape: uniform radiance leaving the front side (the side
// the shape's normal points to), as in Nori and Mitsuba. Not final: the
// emitter bug zoo (renderer/emitters/zoo/) derives its bugs from it.
#pragma once

#include "renderer/emitters/emitter.h"
#include "renderer/emitters/shape_sampling.h"

namespace wb {

class Shape;

class AreaEmitter : public Emitter {
public:
    AreaEmitter(const Shape& shape, const Color3f& radiance);

    Color3f eval(const EmitterQuery& q) const override;
    EmitterSample sample(EmitterQuery& q, const Point2f& u) const override;
    float pdf(const EmitterQuery& q) const override;
    float power() const override;
    std::string to_string() const override;

    const Color3f& radiance() const { return radiance_; }
    const Shape& shape() const { return directions_.shape(); }

protected:
    // The radiance leaving q.p toward q.ref: what eval() returns and what
    // sample() divides by its density (both call it, so that a subclass
    // overriding eval() alone changes eval() alone).
    Color3f emitted(const EmitterQuery& q) const;

private:
    ShapeDirectionSampler directions_;
    Color3f radiance_;
};

}  // namespace wb
