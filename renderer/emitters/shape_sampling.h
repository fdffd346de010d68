// Choosing a direction toward a shape from a reference point, with its
// density per unit solid angle. Spheres seen from outside are sampled within
// the cone they subtend (every direction hits); everything else by uniform
// area, converted to solid angle with the Jacobian d^2 / |cos theta_light|
// (Veach 1997, eq. 8.10).
#pragma once

#include "renderer/emitters/emitter.h"

namespace wb {

class Shape;
class Sphere;
class TriangleMesh;

class ShapeDirectionSampler {
public:
    // Decides once which rule the shape gets (a dynamic_cast per light
    // sample cost 2 % of a cbox render).
    explicit ShapeDirectionSampler(const Shape& shape);

    const Shape& shape() const { return shape_; }

    // Fills q.wi, q.p, q.n and q.distance; returns the solid-angle density
    // of q.wi, or 0 when the sample is unusable (ref on the sampled point,
    // or the point seen exactly edge-on).
    float sample(EmitterQuery& q, const Point2f& u) const;
    // The same for n queries, densities in pdf: when the queries share
    // their ref, a sphere's cone (sphere_cone_formulas.h) or a flat
    // TriangleMesh's area sampling (mesh_area_formulas.h, not a subclass's:
    // the zoo's) in SIMD batches; else one sample() per query.
    void sample_n(size_t n, EmitterQuery* q, const Point2f* u, float* pdf) const;
    // The density sample() gives q.wi, q.p being where q.wi meets the shape
    // first.
    float pdf(const EmitterQuery& q) const;
    // Whether every point sample() draws from `ref` is the first point of
    // the shape along its direction, so that no shadow ray is needed to
    // know the shape does not hide it from itself (shape_sampling.cpp has
    // the proof): a sphere seen from outside its cone threshold or from
    // strictly inside. False for every other shape and case.
    bool samples_first_surface(const Point3f& ref) const;

private:
    const Shape& shape_;
    const Sphere* sphere_;  // the shape when it is a sphere, else null
    const TriangleMesh* mesh_;  // the shape when its area sampling runs in batches, else null
};

}  // namespace wb
