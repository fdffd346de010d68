#include "renderer/shapes/sphere.h"

#include "renderer/shapes/user_geometry.h"
#include "renderer/warps/warps.h"

namespace wb {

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

RTCGeometry Sphere::create_embree_geometry(RTCDevice device) const { return user_geometry::create(device, this); }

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
