// Embree user geometry for analytic shapes (sphere, disk): one primitive
// whose bounds and ray test are the shape's own. T provides
//   BoundingBox3f bbox() const;
//   std::optional<float> intersect(const Point3f& o, const Vector3f& d, float tmin, float tmax) const;
// and completes hits in fill_intersection (Embree only records t and the ids).
#pragma once

#include "renderer/core/bbox.h"
#include "renderer/core/math.h"

#include <embree3/rtcore.h>

#include <optional>

namespace wb::user_geometry {

template <class T>
void bounds(const RTCBoundsFunctionArguments* args) {
    const BoundingBox3f box = static_cast<const T*>(args->geometryUserPtr)->bbox();
    *args->bounds_o = RTCBounds{box.min.x(), box.min.y(), box.min.z(), 0.0f,
                                box.max.x(), box.max.y(), box.max.z(), 0.0f};
}

inline Point3f ray_origin(RTCRayN* ray, unsigned n, unsigned i) {
    return {RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
}
inline Vector3f ray_direction(RTCRayN* ray, unsigned n, unsigned i) {
    return {RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
}

template <class T>
void intersect(const RTCIntersectFunctionNArguments* args) {
    const T* shape = static_cast<const T*>(args->geometryUserPtr);
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i]) continue;
        const std::optional<float> t = shape->intersect(ray_origin(ray, args->N, i), ray_direction(ray, args->N, i),
                                                        RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i));
        if (!t) continue;
        // The normal is recomputed by fill_intersection; Embree only needs
        // the ids and the distance.
        RTCRayN_tfar(ray, args->N, i) = *t;
        RTCHitN_u(hit, args->N, i) = 0.0f;
        RTCHitN_v(hit, args->N, i) = 0.0f;
        RTCHitN_Ng_x(hit, args->N, i) = 0.0f;
        RTCHitN_Ng_y(hit, args->N, i) = 0.0f;
        RTCHitN_Ng_z(hit, args->N, i) = 1.0f;
        RTCHitN_primID(hit, args->N, i) = args->primID;
        RTCHitN_geomID(hit, args->N, i) = args->geomID;
        RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }
}

template <class T>
void occluded(const RTCOccludedFunctionNArguments* args) {
    const T* shape = static_cast<const T*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i]) continue;
        if (shape->intersect(ray_origin(args->ray, args->N, i), ray_direction(args->ray, args->N, i),
                             RTCRayN_tnear(args->ray, args->N, i), RTCRayN_tfar(args->ray, args->N, i)))
            RTCRayN_tfar(args->ray, args->N, i) = -Infinity;  // Embree's "occluded" mark
    }
}

// A committed single-primitive user geometry for `shape`.
template <class T>
RTCGeometry create(RTCDevice device, const T* shape) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, 1);
    rtcSetGeometryUserData(geometry, const_cast<T*>(shape));
    rtcSetGeometryBoundsFunction(geometry, bounds<T>, nullptr);
    rtcSetGeometryIntersectFunction(geometry, intersect<T>);
    rtcSetGeometryOccludedFunction(geometry, occluded<T>);
    rtcCommitGeometry(geometry);
    return geometry;
}

}  // namespace wb::user_geometry
