#include "renderer/shapes/sphere.h"

#include "renderer/warps/warps.h"

namespace wb {
namespace {

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
    const auto* sphere = static_cast<const Sphere*>(args->geometryUserPtr);
    const BoundingBox3f box = sphere->bbox();
    *args->bounds_o = RTCBounds{box.min.x(), box.min.y(), box.min.z(), 0.0f,
                                box.max.x(), box.max.y(), box.max.z(), 0.0f};
}

Point3f ray_origin(RTCRayN* ray, unsigned n, unsigned i) {
    return {RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
}
Vector3f ray_direction(RTCRayN* ray, unsigned n, unsigned i) {
    return {RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
}

void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto* sphere = static_cast<const Sphere*>(args->geometryUserPtr);
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i]) continue;
        const Point3f o = ray_origin(ray, args->N, i);
        const std::optional<float> t =
            sphere->intersect(o, ray_direction(ray, args->N, i), RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i));
        if (!t) continue;
        // The geometric normal is recomputed by fill_intersection; Embree only
        // needs the ids and the distance.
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

void sphere_occluded(const RTCOccludedFunctionNArguments* args) {
    const auto* sphere = static_cast<const Sphere*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i]) continue;
        if (sphere->intersect(ray_origin(args->ray, args->N, i), ray_direction(args->ray, args->N, i),
                              RTCRayN_tnear(args->ray, args->N, i), RTCRayN_tfar(args->ray, args->N, i)))
            RTCRayN_tfar(args->ray, args->N, i) = -Infinity;  // Embree's "occluded" mark
    }
}

}  // namespace

Sphere::Sphere(const Point3f& center, float radius, bool flip_normals)
    : center_(center), radius_(radius), flip_normals_(flip_normals) {}

BoundingBox3f Sphere::bbox() const {
    BoundingBox3f box;
    box.expand_by(center_ - Vector3f::Constant(radius_));
    box.expand_by(center_ + Vector3f::Constant(radius_));
    return box;
}

std::optional<float> Sphere::intersect(const Point3f& o, const Vector3f& d, float tmin, float tmax) const {
    // |o + t d - c|^2 = r^2, solved in double precision with the numerically
    // stable form of the quadratic formula (Press et al., Numerical Recipes, 5.6).
    const Eigen::Vector3d oc = (o - center_).cast<double>(), dd = d.cast<double>();
    const double a = dd.squaredNorm();
    const double b = 2.0 * oc.dot(dd);
    const double c = oc.squaredNorm() - static_cast<double>(radius_) * radius_;
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0 || a == 0.0) return std::nullopt;
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    for (const double t : {t0, t1})
        if (t > tmin && t < tmax) return static_cast<float>(t);
    return std::nullopt;
}

PositionSample Sphere::surface_point(const Vector3f& direction_from_center) const {
    const Vector3f n = direction_from_center.normalized();
    PositionSample s;
    // Re-projecting onto the surface removes the error of o + t d.
    s.p = center_ + radius_ * n;
    s.n = flip_normals_ ? Normal3f(-n) : n;
    s.pdf = 1.0f / area();
    return s;
}

PositionSample Sphere::sample_position(const Point2f& u) const {
    return surface_point(warp::square_to_uniform_sphere(u));
}

RTCGeometry Sphere::create_embree_geometry(RTCDevice device) const {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, 1);
    rtcSetGeometryUserData(geometry, const_cast<Sphere*>(this));
    rtcSetGeometryBoundsFunction(geometry, sphere_bounds, nullptr);
    rtcSetGeometryIntersectFunction(geometry, sphere_intersect);
    rtcSetGeometryOccludedFunction(geometry, sphere_occluded);
    rtcCommitGeometry(geometry);
    return geometry;
}

void Sphere::fill_intersection(const Ray3f& ray, float t, uint32_t, const Point2f&, Intersection& its) const {
    const PositionSample s = surface_point(ray(t) - center_);
    its.t = t;
    its.p = s.p;
    its.geometric = Frame(s.n);
    its.shading = its.geometric;
    its.shape = this;
}

std::string Sphere::to_string() const {
    return fmt::format("Sphere[center ({}, {}, {}), radius {}{}]", center_.x(), center_.y(), center_.z(), radius_,
                       flip_normals_ ? ", flipped normals" : "");
}

}  // namespace wb
