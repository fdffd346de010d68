#include "renderer/emitters/shape_sampling.h"

#include "renderer/shapes/sphere.h"

namespace wb {
namespace {

// Area density -> solid-angle density at q.ref.
float area_to_solid_angle(const EmitterQuery& q, float pdf_area) {
    const float cos_light = std::abs(q.n.dot(q.wi));
    if (cos_light <= 0.0f || !(q.distance > 0.0f)) return 0.0f;
    return pdf_area * q.distance * q.distance / cos_light;
}

float sample_area(const Shape& shape, EmitterQuery& q, const Point2f& u) {
    const PositionSample s = shape.sample_position(u);
    const Vector3f to_light = s.p - q.ref;
    q.distance = to_light.norm();
    if (!(q.distance > 0.0f)) return 0.0f;
    q.wi = to_light / q.distance;
    q.p = s.p;
    q.n = s.n;
    return area_to_solid_angle(q, s.pdf);
}

// The cone of directions from ref toward a sphere that ref lies outside of:
// its axis and 1 - cos(theta_max), computed as sin^2 / (1 + cos) so that
// tiny, distant spheres keep their precision (1 - cos would cancel).
struct VisibleCone {
    Vector3f axis;
    float center_distance;
    float one_minus_cos_max;
};

// Where ref is for the sphere's rule: its squared distance to the centre
// against r^2 (1 + 1e-4), at or below which the cone is not used (inside,
// on, or a hair outside, where the cone degenerates) and area sampling is.
struct SpherePosition {
    Vector3f to_center;
    float d2, r2;
    bool outside_cone_threshold() const { return !(d2 <= r2 * (1.0f + 1e-4f)); }
};

SpherePosition sphere_position(const Sphere& sphere, const Point3f& ref) {
    const Vector3f to_center = sphere.center() - ref;
    return {to_center, to_center.squaredNorm(), sphere.radius() * sphere.radius()};
}

std::optional<VisibleCone> visible_cone(const Sphere& sphere, const Point3f& ref) {
    const SpherePosition where = sphere_position(sphere, ref);
    // Inside (or on) the sphere every direction sees it: no cone.
    if (!where.outside_cone_threshold()) return std::nullopt;
    const float d = std::sqrt(where.d2), inv_d = 1.0f / d;
    const float sin2_max = where.r2 * inv_d * inv_d;
    const float cos_max = std::sqrt(1.0f - sin2_max);
    return VisibleCone{where.to_center * inv_d, d, sin2_max / (1.0f + cos_max)};
}

float cone_pdf(const VisibleCone& cone) { return 1.0f / (2.0f * Pi * cone.one_minus_cos_max); }

// Uniform direction in the cone (pbrt-v3, sec. 14.2.2), then the nearest
// point where it meets the sphere, projected back onto the surface.
float sample_cone(const Sphere& sphere, const VisibleCone& cone, EmitterQuery& q, const Point2f& u) {
    const float h = u.x() * cone.one_minus_cos_max;  // 1 - cos(theta)
    const float cos_theta = 1.0f - h;
    const float sin_theta = safe_sqrt(h * (2.0f - h));
    const float phi = 2.0f * Pi * u.y();
    const Frame frame(cone.axis);
    q.wi = frame.to_world({sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta});
    const float r = sphere.radius();
    const float along = cone.center_distance * cos_theta;
    const float off_axis2 = sqr(cone.center_distance * sin_theta);
    const float t = along - safe_sqrt(r * r - off_axis2);
    const Vector3f radial = q.ref + t * q.wi - sphere.center();
    const Vector3f outward = radial * (1.0f / radial.norm());
    q.p = sphere.center() + r * outward;
    q.n = sphere.flip_normals() ? Vector3f(-outward) : outward;
    // The projection moved the point by a rounding error only: t is its distance.
    q.distance = t;
    return cone_pdf(cone);
}

}  // namespace

ShapeDirectionSampler::ShapeDirectionSampler(const Shape& shape)
    : shape_(shape), sphere_(dynamic_cast<const Sphere*>(&shape)) {}

float ShapeDirectionSampler::sample(EmitterQuery& q, const Point2f& u) const {
    if (sphere_)
        if (const auto cone = visible_cone(*sphere_, q.ref)) return sample_cone(*sphere_, *cone, q, u);
    return sample_area(shape_, q, u);
}

// A sphere's sample is the first point of the sphere along its ray:
// - From beyond the cone threshold, sample_cone() returns the nearer root t0
//   of |ref + t wi - c|^2 = r^2 (t = along - sqrt(r^2 - off_axis^2)). A line
//   meets a sphere in at most two points, t0 <= t1, so no point of the
//   sphere lies on the ray before t0.
// - From strictly inside (d^2 < r^2), area sampling: f(t) = |ref + t wi - c|^2
//   is a convex quadratic with f(0) < r^2 and f(t*) = r^2 at the sampled
//   point, so f < r^2 on [0, t*): the ray stays inside the ball until it
//   reaches the point (the convexity of the ball).
// - In the shell r^2 <= d^2 <= r^2 (1 + 1e-4) area sampling draws points of
//   the far side from outside, which the near side hides: no such claim.
bool ShapeDirectionSampler::samples_first_surface(const Point3f& ref) const {
    if (!sphere_) return false;
    const SpherePosition where = sphere_position(*sphere_, ref);
    return where.outside_cone_threshold() || where.d2 < where.r2;
}

float ShapeDirectionSampler::pdf(const EmitterQuery& q) const {
    if (sphere_)
        if (const auto cone = visible_cone(*sphere_, q.ref)) return cone_pdf(*cone);
    return area_to_solid_angle(q, shape_.pdf_position());
}

}  // namespace wb
