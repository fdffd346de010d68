// Domains of the chi-square test: where the samples live and how that set is
// cut into a grid of cells.
//
// A domain is a bijection between the parameter square [0,1]^2 (the grid is
// regular there) and the set the samples live in (a planar region or the unit
// sphere), together with the Jacobian |det d point / d p|. The expected count
// of cell C is N * integral over C of pdf(point(p)) * J(p) dp, which is exact
// for any smooth bijection with its exact Jacobian (docs/validation.md, "Why
// a warped domain is exact"). Points are 3D: planar domains use z = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wb::stats {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// The point for parameter p and |det d point / d p| there. `valid` is false
// where p lies outside the part of the parameter square the domain uses (the
// halves of a split domain); the integrand is zero there.
struct Chart {
    Vec3 point = Vec3::Zero();
    double jacobian = 0;
    bool valid = false;
};

// n points as columns x[i], y[i], z[i] (the chi2 engine's SampleColumns).
struct PointColumns {
    const double* x;
    const double* y;
    const double* z;
    Vec3 operator[](size_t i) const { return {x[i], y[i], z[i]}; }
};

class Domain {
public:
    virtual ~Domain() = default;
    virtual Chart chart(const Vec2& p) const = 0;
    // The charts of n parameters: chart() one after another, or a SIMD
    // kernel of the same formula where a domain has one (the sphere, warped
    // sphere, hemisphere and split sphere: the *_chart of validation/stats/
    // *_param.h, whose one-lane case is their chart()). The integration of
    // the expected counts asks for its rule points this way.
    virtual void charts_n(size_t n, const Vec2* params, Chart* out) const;
    // Parameter of point x, or nothing when x is not in the domain.
    virtual std::optional<Vec2> to_param(const Vec3& x) const = 0;
    // The cells (cell_index) of n points on a res_x x res_y grid, -1 for a
    // point not in the domain: to_param point after point, or a SIMD kernel
    // of the same formula where a domain has one (the sphere, warped sphere,
    // hemisphere, split sphere, disk and plane: validation/stats/*_param.h,
    // whose one-lane case is their to_param).
    virtual void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const;
    // Total measure (area or solid angle) covered by the domain.
    virtual double measure() const = 0;
    // Directions on the unit sphere (else points of the plane, z = 0).
    virtual bool spherical() const { return true; }
    virtual std::string name() const = 0;
    // Parameter lines x = const and y = const along which the integrand
    // pdf * J is known to jump (the texel edges of a piecewise-constant
    // density in a chart aligned with its texels): the cubature starts from
    // rectangles cut there. None by default.
    virtual std::vector<double> jumps_x() const { return {}; }
    virtual std::vector<double> jumps_y() const { return {}; }
};

// [0,1]^2, the identity.
std::unique_ptr<Domain> make_square_domain();
// [-1,1]^2 (the tent warp's range).
std::unique_ptr<Domain> make_symmetric_square_domain();
// The unit disk, equal-area in (r^2, phi).
std::unique_ptr<Domain> make_disk_domain();
// The unit sphere, equal-area in (phi, cos theta): p = (phi / 2 pi, (cos theta + 1) / 2).
std::unique_ptr<Domain> make_sphere_domain();
// The unit sphere in polar coordinates (phi', theta') around `centre`, with
// the polar angle warped by s = g(1 - cos theta'), g(u) = u / (u + k) * (2 + k) / 2,
// so that half of the rows cover 1 - cos theta' <= k: a lobe of angular
// radius ~ sqrt(2 k) is spread over many cells whatever its width.
std::unique_ptr<Domain> make_warped_sphere_domain(const Vec3& centre, double k);
// One hemisphere (z >= 0 when `upper`, else z <= 0) centred on `centre`, a
// direction of that hemisphere, with no discontinuity at the horizon: the
// hemisphere is mapped to the unit disk by the equal-area map q = (x, y) /
// sqrt(1 + |z|), the disk onto itself by the Moebius automorphism
// w = (q - a) / (1 - conj(a) q) that sends the centre's image a to 0, and w
// is binned in polar coordinates (arg w / 2 pi, g(|w|^2)) with
// g(v) = v / (v + k) * (1 + k). The horizon is the last row.
std::unique_ptr<Domain> make_hemisphere_domain(const Vec3& centre, double k, bool upper);
// The sphere split at the equator: rows y < 1/2 are the upper hemisphere
// domain, rows y >= 1/2 the lower one. Each is centred on the lobe of its
// hemisphere (reflection and refraction of a dielectric). Both halves must
// be make_hemisphere_domain's (std::invalid_argument otherwise): the split
// sphere bins a batch mixing both halves with one formula
// (hemisphere_param.h).
std::unique_ptr<Domain> make_split_sphere_domain(std::unique_ptr<Domain> upper, std::unique_ptr<Domain> lower);

// Cell of parameter p on a res_x x res_y grid (row-major, y rows), with p = 1
// falling in the last cell.
inline int cell_index(const Vec2& p, int res_x, int res_y) {
    const int ix = std::min(static_cast<int>(p.x() * res_x), res_x - 1);
    const int iy = std::min(static_cast<int>(p.y() * res_y), res_y - 1);
    return iy * res_x + ix;
}

}  // namespace wb::stats
