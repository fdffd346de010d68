#include "renderer/warps/warps.h"

#include "renderer/core/one_lane.h"
#include "renderer/warps/microfacet.h"
#include "renderer/warps/warp_formulas.h"
#include "renderer/warps/warp_kernels.h"

namespace wb::warp {
namespace {

constexpr float PiOver4 = 0.25f * Pi;

// Angle of (x, y) in [0, 2 pi), mapped to [0, 1).
float phi_to_unit(float x, float y) {
    float phi = std::atan2(y, x);
    if (phi < 0.0f) phi += 2.0f * Pi;
    return std::min(phi * Inv2Pi, OneMinusEpsilon);
}


Vector3f direction_from_z(float z, float v) { return simd::eigen_vector(formula::direction_from_z(z, v)); }

// 1D tent on [-1, 1] by inverting its CDF, piecewise quadratic.
float unit_to_tent(float u) { return u < 0.5f ? std::sqrt(2.0f * u) - 1.0f : 1.0f - std::sqrt(2.0f - 2.0f * u); }
float tent_to_unit(float x) { return x < 0.0f ? 0.5f * sqr(x + 1.0f) : 1.0f - 0.5f * sqr(1.0f - x); }
float tent_pdf(float x) { return std::abs(x) <= 1.0f ? 1.0f - std::abs(x) : 0.0f; }

bool in_unit_square(const Point2f& p) { return p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1; }
bool in_unit_disk(const Point2f& p) { return p.squaredNorm() <= 1.0f; }

}  // namespace

Point2f square_to_uniform_square(const Point2f& u) { return u; }
float square_to_uniform_square_pdf(const Point2f& p) { return in_unit_square(p) ? 1.0f : 0.0f; }

Point2f square_to_tent(const Point2f& u) { return {unit_to_tent(u.x()), unit_to_tent(u.y())}; }
float square_to_tent_pdf(const Point2f& p) { return tent_pdf(p.x()) * tent_pdf(p.y()); }
Point2f tent_to_square(const Point2f& p) { return {tent_to_unit(p.x()), tent_to_unit(p.y())}; }

Point2f square_to_uniform_disk(const Point2f& u) {
    // The area inside radius r is r^2, so r = sqrt(u) makes it uniform.
    const float r = std::sqrt(u.x());
    const float phi = 2.0f * Pi * u.y();
    return {r * std::cos(phi), r * std::sin(phi)};
}
float square_to_uniform_disk_pdf(const Point2f& p) { return in_unit_disk(p) ? InvPi : 0.0f; }
Point2f uniform_disk_to_square(const Point2f& p) { return {std::min(p.squaredNorm(), 1.0f), phi_to_unit(p.x(), p.y())}; }

Point2f square_to_concentric_disk(const Point2f& u) {
    const simd::Vec2<float> d = formula::square_to_concentric_disk(simd::one_lane(u));
    return {d.x, d.y};
}
float square_to_concentric_disk_pdf(const Point2f& p) { return square_to_uniform_disk_pdf(p); }

Point2f concentric_disk_to_square(const Point2f& p) {
    const float r = std::min(p.norm(), 1.0f);
    float phi = std::atan2(p.y(), p.x());
    if (phi < -PiOver4) phi += 2.0f * Pi;  // now in [-pi/4, 7 pi/4)
    float ox, oy;
    if (phi < PiOver4) {  // right wedge: r = ox, theta = pi/4 oy/ox
        ox = r;
        oy = r * phi / PiOver4;
    } else if (phi < 3.0f * PiOver4) {  // top: r = oy, theta = pi/2 - pi/4 ox/oy
        oy = r;
        ox = r * (2.0f * PiOver4 - phi) / PiOver4;
    } else if (phi < 5.0f * PiOver4) {  // left: r = ox < 0, angle theta + pi
        ox = -r;
        oy = -r * (phi - Pi) / PiOver4;
    } else {  // bottom: r = oy < 0, angle theta + pi
        oy = -r;
        ox = -r * (2.0f * PiOver4 - (phi - Pi)) / PiOver4;
    }
    return {0.5f * (ox + 1.0f), 0.5f * (oy + 1.0f)};
}

Vector3f square_to_uniform_sphere(const Point2f& u) {
    return simd::eigen_vector(formula::square_to_uniform_sphere(simd::one_lane(u)));
}
void square_to_uniform_sphere_n(size_t n, const Point2f* u, Vector3f* out) { WB_SIMD_CALL(uniform_sphere_n, n, u, out); }
float square_to_uniform_sphere_pdf(const Vector3f&) { return Inv4Pi; }
Point2f uniform_sphere_to_square(const Vector3f& v) {
    return {std::clamp(0.5f * (1.0f - v.z()), 0.0f, 1.0f), phi_to_unit(v.x(), v.y())};
}

Vector3f square_to_uniform_hemisphere(const Point2f& u) { return direction_from_z(u.x(), u.y()); }
float square_to_uniform_hemisphere_pdf(const Vector3f& v) { return v.z() >= 0.0f ? Inv2Pi : 0.0f; }
Point2f uniform_hemisphere_to_square(const Vector3f& v) {
    return {std::clamp(v.z(), 0.0f, 1.0f), phi_to_unit(v.x(), v.y())};
}

Vector3f square_to_cosine_hemisphere(const Point2f& u) {
    return simd::eigen_vector(formula::square_to_cosine_hemisphere(simd::one_lane(u)));
}
void square_to_cosine_hemisphere_n(size_t n, const Point2f* u, Vector3f* out) {
    WB_SIMD_CALL(cosine_hemisphere_n, n, u, out);
}
float square_to_cosine_hemisphere_pdf(const Vector3f& v) { return v.z() > 0.0f ? v.z() * InvPi : 0.0f; }
Point2f cosine_hemisphere_to_square(const Vector3f& v) { return concentric_disk_to_square({v.x(), v.y()}); }

Vector3f square_to_uniform_spherical_cap(const Point2f& u, float cos_theta_max) {
    // z is uniform on [cos_theta_max, 1], as for the whole sphere.
    return direction_from_z(1.0f - u.x() * (1.0f - cos_theta_max), u.y());
}
float square_to_uniform_spherical_cap_pdf(const Vector3f& v, float cos_theta_max) {
    return v.z() >= cos_theta_max ? Inv2Pi / (1.0f - cos_theta_max) : 0.0f;
}
Point2f uniform_spherical_cap_to_square(const Vector3f& v, float cos_theta_max) {
    return {std::clamp((1.0f - v.z()) / (1.0f - cos_theta_max), 0.0f, 1.0f), phi_to_unit(v.x(), v.y())};
}

Point2f square_to_uniform_triangle(const Point2f& u) {
    return simd::eigen_point(formula::square_to_uniform_triangle(simd::one_lane(u)));
}
float square_to_uniform_triangle_pdf(const Point2f& p) {
    return p.x() >= 0.0f && p.y() >= 0.0f && p.x() + p.y() <= 1.0f ? 2.0f : 0.0f;
}
Point2f uniform_triangle_to_square(const Point2f& p) {
    const float su = 1.0f - p.x();
    return {su * su, su > 0.0f ? std::min(p.y() / su, 1.0f) : 0.0f};
}

namespace {
MicrofacetDistribution beckmann(float alpha) { return {MicrofacetType::Beckmann, alpha}; }
MicrofacetDistribution ggx(float alpha) { return {MicrofacetType::GGX, alpha}; }
}  // namespace

Vector3f square_to_beckmann(const Point2f& u, float alpha) { return beckmann(alpha).sample(u); }
void square_to_beckmann_n(size_t n, const Point2f* u, float alpha, Vector3f* out) {
    WB_SIMD_CALL(microfacet_sample_n, n, u, alpha, true, out);
}
float square_to_beckmann_pdf(const Vector3f& m, float alpha) { return beckmann(alpha).pdf(m); }
Point2f beckmann_to_square(const Vector3f& m, float alpha) { return beckmann(alpha).invert(m); }

Vector3f square_to_ggx(const Point2f& u, float alpha) { return ggx(alpha).sample(u); }
void square_to_ggx_n(size_t n, const Point2f* u, float alpha, Vector3f* out) {
    WB_SIMD_CALL(microfacet_sample_n, n, u, alpha, false, out);
}
float square_to_ggx_pdf(const Vector3f& m, float alpha) { return ggx(alpha).pdf(m); }
Point2f ggx_to_square(const Vector3f& m, float alpha) { return ggx(alpha).invert(m); }

Vector3f square_to_beckmann_visible(const Point2f& u, const Vector3f& wi, float alpha) {
    return beckmann(alpha).sample_visible(wi, u);
}
void square_to_beckmann_visible_n(size_t n, const Point2f* u, const Vector3f& wi, float alpha, Vector3f* out) {
    WB_SIMD_CALL(microfacet_visible_sample_n, n, u, wi, alpha, true, out);
}
float square_to_beckmann_visible_pdf(const Vector3f& m, const Vector3f& wi, float alpha) {
    return beckmann(alpha).pdf_visible(wi, m);
}
Vector3f square_to_ggx_visible(const Point2f& u, const Vector3f& wi, float alpha) {
    return ggx(alpha).sample_visible(wi, u);
}
void square_to_ggx_visible_n(size_t n, const Point2f* u, const Vector3f& wi, float alpha, Vector3f* out) {
    WB_SIMD_CALL(microfacet_visible_sample_n, n, u, wi, alpha, false, out);
}
float square_to_ggx_visible_pdf(const Vector3f& m, const Vector3f& wi, float alpha) {
    return ggx(alpha).pdf_visible(wi, m);
}

}  // namespace wb::warp
