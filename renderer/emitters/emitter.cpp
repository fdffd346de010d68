#include "renderer/emitters/emitter.h"

#include "renderer/shapes/intersection.h"

namespace wb {

EmitterQuery::EmitterQuery(const Point3f& ref_, const Vector3f& wi_, const Intersection& its)
    : ref(ref_), wi(wi_), p(its.p), n(its.shading.n), distance((its.p - ref_).norm()) {}

EmitterQuery EmitterQuery::escaped(const Point3f& ref, const Vector3f& wi) {
    EmitterQuery q(ref);
    q.wi = wi;
    return q;
}

void Emitter::sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const {
    for (size_t i = 0; i < n; ++i) out[i] = sample(q[i], u[i]);
}

void Emitter::pdf_n(size_t n, const EmitterQuery* q, float* out) const {
    for (size_t i = 0; i < n; ++i) out[i] = pdf(q[i]);
}

}  // namespace wb
