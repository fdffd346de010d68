#include "renderer/emitters/envmap.h"

#include "renderer/core/one_lane.h"
#include "renderer/emitters/envmap_kernels.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace wb {
namespace {

// Mitsuba's minimum size (Bitmap::pad_to(2, 3) in envmap.cpp).
constexpr int MinWidth = 2, MinHeight = 3;

envmap_formula::Linear linear_part(const Matrix4f& m) {
    envmap_formula::Linear l;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) l[size_t(3 * r + c)] = m(r, c);
    return l;
}

}  // namespace

EnvmapTexels envmap_texels(const Image& image) {
    EnvmapTexels t;
    t.width = std::max(image.width(), MinWidth);
    t.height = std::max(image.height(), MinHeight);
    t.rgb.resize(size_t(t.width) * size_t(t.height));
    const bool grey = image.channel_count() < 3;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            const int sx = std::min(x, image.width() - 1), sy = std::min(y, image.height() - 1);
            t.rgb[size_t(y) * size_t(t.width) + size_t(x)] =
                grey ? Color3f::Constant(image.at(sx, sy, 0)) : image.color(sx, sy);
        }
    return t;
}

std::vector<float> EnvmapEmitter::cell_weights(const EnvmapTexels& t, bool sin_theta_weighted) {
    const int rows = t.height - 1;
    std::vector<float> w(size_t(t.width) * size_t(rows));
    for (int y = 0; y < rows; ++y) {
        const double theta0 = Pi * double(y) / rows, theta1 = Pi * double(y + 1) / rows;
        const double band = sin_theta_weighted ? (std::cos(theta0) - std::cos(theta1)) / (theta1 - theta0) : 1.0;
        for (int x = 0; x < t.width; ++x) {
            const int x1 = (x + 1) % t.width;
            const double corners = double(luminance(t.at(x, y))) + luminance(t.at(x1, y)) + luminance(t.at(x, y + 1)) +
                                   luminance(t.at(x1, y + 1));
            w[size_t(y) * size_t(t.width) + size_t(x)] = float(std::max(0.0, 0.25 * corners * band));
        }
    }
    return w;
}

EnvmapEmitter::EnvmapEmitter(EnvmapTexels texels, float scale, const Transform& to_world, float scene_radius)
    : texels_(std::move(texels)),
      scale_(scale),
      to_world_(to_world),
      to_world_linear_(linear_part(to_world.matrix())),
      from_world_linear_(linear_part(to_world.inverse().matrix())),
      scene_radius_(scene_radius),
      distribution_(cell_weights(texels_), texels_.width, texels_.height - 1) {}

Point2f EnvmapEmitter::direction_to_uv(const Vector3f& d) {
    return simd::eigen_point(envmap_formula::direction_to_uv(simd::one_lane(d)));
}

Vector3f EnvmapEmitter::uv_to_direction(const Point2f& uv) {
    return simd::eigen_vector(envmap_formula::uv_to_direction(simd::one_lane(uv)));
}

Color3f EnvmapEmitter::lookup(const Point2f& uv) const {
    const auto texel = [&](float x, float y) {
        const Color3f& c = texels_.at(int(x), int(y));
        return simd::Vec3<float>{c[0], c[1], c[2]};
    };
    const auto L = envmap_formula::bilinear_lookup(simd::one_lane(uv), texels_.width, texels_.height, scale_, texel);
    return {L.x, L.y, L.z};
}

void EnvmapEmitter::lookup_n(size_t n, const Point2f* uv, Color3f* out) const {
    WB_SIMD_CALL(envmap_radiance_n, n, uv, texels_.rgb.data()->data(), texels_.width, texels_.height, scale_, out);
}

Color3f EnvmapEmitter::eval(const EmitterQuery& q) const {
    return lookup(simd::eigen_point(envmap_formula::image_point(from_world_linear_, simd::one_lane(q.wi)).uv));
}

void EnvmapEmitter::sample_cell_points(size_t n, const Point2f* u, Point2f* s) const { distribution_.sample_n(n, u, s, nullptr); }
void EnvmapEmitter::cell_densities(size_t n, const Point2f* s, float* out) const { distribution_.pdf_n(n, s, out); }
float EnvmapEmitter::solid_angle_density(float density, float sin_theta) const {
    return density / (2.0f * Pi * Pi * sin_theta);
}

// Back to the distribution's square: remove the half texel, wrap to [0, 1).
Point2f EnvmapEmitter::square_point(const Point2f& uv) const {
    float x = uv.x() - half_texel();
    x -= std::floor(x);
    return {std::min(x, OneMinusEpsilon), uv.y()};
}

void EnvmapEmitter::densities_at(size_t n, const Point2f* uv, const float* sin_theta, float* out) const {
    thread_local std::vector<Point2f> s;
    s.resize(n);
    for (size_t i = 0; i < n; ++i) s[i] = square_point(uv[i]);
    cell_densities(n, s.data(), out);
    for (size_t i = 0; i < n; ++i) out[i] = solid_angle_density(out[i], sin_theta[i]);
}

float EnvmapEmitter::density_at(const Point2f& uv, float sin_theta) const {
    const Point2f s = square_point(uv);
    float density;
    cell_densities(1, &s, &density);
    return solid_angle_density(density, sin_theta);
}

// The density and radiance are those of the direction returned, as a ray
// along it finds them (pdf(), eval()): the round trip through the
// direction can move a point on a cell's edge into its neighbour, and the
// integrators' MIS weight sees only the direction. The direction's uv is
// found once for both (envmap_formula::sampled_direction).
EmitterSample EnvmapEmitter::finish_sample(EmitterQuery& q, const Color3f& radiance, float pdf) const {
    q.distance = Infinity;
    if (!(distribution_.total() > 0) || !(pdf > 0)) return {};
    return {radiance / pdf, pdf};
}

EmitterSample EnvmapEmitter::sample(EmitterQuery& q, const Point2f& u) const {
    Point2f s;
    sample_cell_points(1, &u, &s);
    const auto d = envmap_formula::sampled_direction(simd::one_lane(s), sample_u_offset(), to_world_linear_,
                                                     from_world_linear_);
    q.wi = simd::eigen_vector(d.wi);
    const Point2f uv = simd::eigen_point(d.at.uv);
    return finish_sample(q, lookup(uv), density_at(uv, d.at.sin_theta));
}

void EnvmapEmitter::sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const {
    thread_local std::vector<Point2f> s, uv;
    thread_local std::vector<Vector3f> wi;
    thread_local std::vector<float> sin_theta, pdf;
    thread_local std::vector<Color3f> radiance;
    s.resize(n), uv.resize(n), wi.resize(n), sin_theta.resize(n), pdf.resize(n), radiance.resize(n);
    sample_cell_points(n, u, s.data());
    WB_SIMD_CALL(envmap_sampled_directions_n, n, s.data(), sample_u_offset(), to_world_linear_.data(),
                 from_world_linear_.data(), wi.data(), uv.data(), sin_theta.data());
    lookup_n(n, uv.data(), radiance.data());
    densities_at(n, uv.data(), sin_theta.data(), pdf.data());
    for (size_t i = 0; i < n; ++i) {
        q[i].wi = wi[i];
        out[i] = finish_sample(q[i], radiance[i], pdf[i]);
    }
}

float EnvmapEmitter::pdf(const EmitterQuery& q) const {
    const auto at = envmap_formula::image_point(from_world_linear_, simd::one_lane(q.wi));
    return density_at(simd::eigen_point(at.uv), at.sin_theta);
}

void EnvmapEmitter::pdf_n(size_t n, const EmitterQuery* q, float* out) const {
    thread_local std::vector<Vector3f> wi;
    thread_local std::vector<Point2f> uv;
    thread_local std::vector<float> sin_theta;
    wi.resize(n), uv.resize(n), sin_theta.resize(n);
    for (size_t i = 0; i < n; ++i) wi[i] = q[i].wi;
    WB_SIMD_CALL(envmap_image_points_n, n, wi.data(), from_world_linear_.data(), uv.data(), sin_theta.data());
    densities_at(n, uv.data(), sin_theta.data(), out);
}

// What an environment delivers through a disk of the scene's radius
// (pbrt-v3, sec. 12.6, as for the constant emitter): pi r^2 times the
// integral of the luminance over the sphere, which the cell weights give:
// int L d omega = int int L sin theta 2 pi^2 ds dt ~ 2 pi^2 (sum of weights) / cells.
float EnvmapEmitter::power() const {
    const double cells = double(distribution_.width()) * distribution_.height();
    const double radiance_integral = 2.0 * Pi * Pi * distribution_.total() / cells;
    return float(Pi * sqr(scene_radius_) * scale_ * radiance_integral);
}

std::string EnvmapEmitter::to_string() const {
    return fmt::format("EnvmapEmitter[{} x {} texels, scale {}]", texels_.width, texels_.height, scale_);
}

}  // namespace wb
