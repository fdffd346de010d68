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
    // Column x's sample at u = (x + 1/2) / W (periodic), row y's at
    // v = y / (H - 1) (clamped): x = u W - 1/2, y = v (H - 1), then bilinear.
    const int W = texels_.width, H = texels_.height;
    const float u = uv.x() - std::floor(uv.x()), v = std::clamp(uv.y(), 0.0f, 1.0f);
    const float px = u * float(W) - 0.5f, py = v * float(H - 1);
    const float fx = std::floor(px), fy = std::floor(py);
    const float wx = px - fx, wy = py - fy;
    // fx is in [-1, W - 1] (u in [0, 1]): column -1 is the last one.
    const int x0 = fx < 0 ? W - 1 : std::min(int(fx), W - 1), x1 = x0 + 1 == W ? 0 : x0 + 1;
    const int y0 = std::clamp(int(fy), 0, H - 1), y1 = std::min(y0 + 1, H - 1);
    const Color3f top = (1 - wx) * texels_.at(x0, y0) + wx * texels_.at(x1, y0);
    const Color3f bottom = (1 - wx) * texels_.at(x0, y1) + wx * texels_.at(x1, y1);
    return scale_ * ((1 - wy) * top + wy * bottom);
}

Color3f EnvmapEmitter::eval(const EmitterQuery& q) const {
    return lookup(simd::eigen_point(envmap_formula::image_point(from_world_linear_, simd::one_lane(q.wi)).uv));
}

void EnvmapEmitter::sample_cell_points(size_t n, const Point2f* u, Point2f* s) const { distribution_.sample_n(n, u, s, nullptr); }
float EnvmapEmitter::cell_density(const Point2f& s) const { return distribution_.pdf(s); }
float EnvmapEmitter::solid_angle_density(float density, float sin_theta) const {
    return density / (2.0f * Pi * Pi * sin_theta);
}

float EnvmapEmitter::density_at(const Point2f& uv, float sin_theta) const {
    // Back to the distribution's square: remove the half texel, wrap to [0, 1).
    float s = uv.x() - half_texel();
    s -= std::floor(s);
    return solid_angle_density(cell_density({std::min(s, OneMinusEpsilon), uv.y()}), sin_theta);
}

// The density and radiance are those of the direction returned, as a ray
// along it finds them (pdf(), eval()): the round trip through the
// direction can move a point on a cell's edge into its neighbour, and the
// integrators' MIS weight sees only the direction. The direction's uv is
// found once for both (envmap_formula::sampled_direction).
EmitterSample EnvmapEmitter::finish_sample(EmitterQuery& q, const Point2f& uv, float sin_theta) const {
    q.distance = Infinity;
    if (!(distribution_.total() > 0)) return {};
    const float pdf = density_at(uv, sin_theta);
    if (!(pdf > 0)) return {};
    return {lookup(uv) / pdf, pdf};
}

EmitterSample EnvmapEmitter::sample(EmitterQuery& q, const Point2f& u) const {
    Point2f s;
    sample_cell_points(1, &u, &s);
    const auto d = envmap_formula::sampled_direction(simd::one_lane(s), sample_u_offset(), to_world_linear_,
                                                     from_world_linear_);
    q.wi = simd::eigen_vector(d.wi);
    return finish_sample(q, simd::eigen_point(d.at.uv), d.at.sin_theta);
}

void EnvmapEmitter::sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const {
    thread_local std::vector<Point2f> s, uv;
    thread_local std::vector<Vector3f> wi;
    thread_local std::vector<float> sin_theta;
    s.resize(n), uv.resize(n), wi.resize(n), sin_theta.resize(n);
    sample_cell_points(n, u, s.data());
    WB_SIMD_CALL(envmap_sampled_directions_n, n, s.data(), sample_u_offset(), to_world_linear_.data(),
                 from_world_linear_.data(), wi.data(), uv.data(), sin_theta.data());
    for (size_t i = 0; i < n; ++i) {
        q[i].wi = wi[i];
        out[i] = finish_sample(q[i], uv[i], sin_theta[i]);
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
    for (size_t i = 0; i < n; ++i) out[i] = density_at(uv[i], sin_theta[i]);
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
