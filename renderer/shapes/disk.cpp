#include "renderer/shapes/disk.h"

#include "renderer/shapes/user_geometry.h"
#include "renderer/warps/warps.h"

#include <stdexcept>

namespace wb {

Disk::Disk(const Transform& to_world, bool flip_normals)
    : to_world_(to_world),
      center_(to_world.apply_point(Point3f(0, 0, 0))),
      u_(to_world.apply_vector(Vector3f(1, 0, 0))),
      v_(to_world.apply_vector(Vector3f(0, 1, 0))) {
    // The image of the unit disk is an ellipse of area pi |u x v| (the
    // linear map's area scaling in the disk's plane).
    area_ = Pi * u_.cross(v_).norm();
    const Normal3f n = to_world.apply_normal(Normal3f(0, 0, 1));
    if (!(area_ > 0.0f) || !std::isfinite(area_) || !(n.norm() > 0.0f) || !n.allFinite())
        throw std::invalid_argument("a disk's to_world must not squash it to zero area");
    normal_ = flip_normals ? Normal3f(-n.normalized()) : n.normalized();
}

BoundingBox3f Disk::bbox() const {
    // Along axis i the ellipse c + cos(phi) u + sin(phi) v reaches
    // c_i +- sqrt(u_i^2 + v_i^2).
    const Vector3f extent = (u_.cwiseAbs2() + v_.cwiseAbs2()).cwiseSqrt();
    BoundingBox3f box;
    box.expand_by(center_ - extent);
    box.expand_by(center_ + extent);
    return box;
}

std::optional<float> Disk::intersect(const Point3f& o, const Vector3f& d, float tmin, float tmax) const {
    // In the disk's local frame (an affine map keeps the ray parameter t):
    // the plane z = 0, then x^2 + y^2 <= 1. Double precision, like the sphere.
    const Eigen::Matrix4d inv = to_world_.inverse_matrix().cast<double>();
    const Eigen::Vector3d lo = inv.topLeftCorner<3, 3>() * o.cast<double>() + inv.topRightCorner<3, 1>();
    const Eigen::Vector3d ld = inv.topLeftCorner<3, 3>() * d.cast<double>();
    if (ld.z() == 0.0) return std::nullopt;
    const double t = -lo.z() / ld.z();
    if (!(t > tmin && t < tmax)) return std::nullopt;
    const double x = lo.x() + t * ld.x(), y = lo.y() + t * ld.y();
    if (x * x + y * y > 1.0) return std::nullopt;
    return static_cast<float>(t);
}

PositionSample Disk::sample_position(const Point2f& u) const {
    // A linear map scales every area by the same factor, so uniform on the
    // unit disk stays uniform on the ellipse.
    const Point2f local = warp::square_to_concentric_disk(u);
    PositionSample s;
    s.p = center_ + local.x() * u_ + local.y() * v_;
    s.n = normal_;
    s.pdf = 1.0f / area_;
    return s;
}

RTCGeometry Disk::create_embree_geometry(RTCDevice device) const { return user_geometry::create(device, this); }

void Disk::fill_intersection(const Ray3f& ray, float t, uint32_t, const Point2f&, Intersection& its) const {
    its.t = t;
    // Projected onto the plane, which removes the error of o + t d.
    const Point3f p = ray(t);
    its.p = p - normal_.dot(p - center_) * normal_;
    its.geometric = Frame(normal_);
    its.shading = its.geometric;
    its.shape = this;
}

std::string Disk::to_string() const {
    return fmt::format("Disk[center ({}, {}, {}), normal ({}, {}, {}), area {}]", center_.x(), center_.y(),
                       center_.z(), normal_.x(), normal_.y(), normal_.z(), area_);
}

}  // namespace wb
