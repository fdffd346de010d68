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
    // The shape's directions in batches (ShapeDirectionSampler::sample_n: a
    // sphere's cone in SIMD), then the samples as sample() finishes each
    // (SIMD: area_emission_kernels.h). A
    // subclass that overrides sample() must override this too (the zoo's
    // override pdf(), eval() or the mesh's sample_position, which the
    // per-query path of a mesh calls).
    void sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const override;
    float pdf(const EmitterQuery& q) const override;
    float power() const override;
    std::string to_string() const override;

    const Color3f& radiance() const { return radiance_; }
    const Shape& shape() const { return directions_.shape(); }

protected:
    // The radiance leaving q.p toward q.ref: what eval() returns (a subclass
    // overriding eval() changes eval() alone).
    Color3f emitted(const EmitterQuery& q) const;
    // The sample of the direction the shape's sampler chose with density pdf
    // (area_emission_formulas.h: the radiance emitted() gives, over pdf).
    EmitterSample sampled(const EmitterQuery& q, float pdf) const;

private:
    ShapeDirectionSampler directions_;
    Color3f radiance_;
};

}  // namespace wb
