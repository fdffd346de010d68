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

}  // namespace wb
