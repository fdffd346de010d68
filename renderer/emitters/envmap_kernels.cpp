// The environment map's mapping (envmap_formulas.h) on batches of floats.
#include "renderer/core/simd_target.h"
#include "renderer/emitters/envmap_formulas.h"
#include "renderer/emitters/envmap_kernels.h"

#include <algorithm>

namespace wb::simd::WB_SIMD_ISA {
namespace {

envmap_formula::Linear linear_of(const float* m) {
    envmap_formula::Linear l;
    std::copy(m, m + 9, l.begin());
    return l;
}

void store(const envmap_formula::ImagePoint<Floats>& at, size_t first, size_t count, Point2f* uv, float* sin_theta) {
    scatter(at.uv.x, first, count, [&](size_t i, float v) { uv[i].x() = v; });
    scatter(at.uv.y, first, count, [&](size_t i, float v) { uv[i].y() = v; });
    scatter(at.sin_theta, first, count, [&](size_t i, float v) { sin_theta[i] = v; });
}

}  // namespace

void envmap_sampled_directions_n(size_t n, const Point2f* s, float u_offset, const float* to_world, const float* from_world,
                                 Vector3f* wi, Point2f* uv, float* sin_theta) {
    if (n == 0) return;
    const envmap_formula::Linear to = linear_of(to_world), from = linear_of(from_world);
    const auto s_x = strided(&s[0].x(), sizeof(Point2f)), s_y = strided(&s[0].y(), sizeof(Point2f));
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec2<Floats> point{s_x(first, count), s_y(first, count)};
        const auto d = envmap_formula::sampled_direction(point, u_offset, to, from);
        scatter(d.wi.x, first, count, [&](size_t i, float v) { wi[i].x() = v; });
        scatter(d.wi.y, first, count, [&](size_t i, float v) { wi[i].y() = v; });
        scatter(d.wi.z, first, count, [&](size_t i, float v) { wi[i].z() = v; });
        store(d.at, first, count, uv, sin_theta);
    });
}

void envmap_image_points_n(size_t n, const Vector3f* wi, const float* from_world, Point2f* uv, float* sin_theta) {
    if (n == 0) return;
    const envmap_formula::Linear from = linear_of(from_world);
    const auto wi_x = strided(&wi[0].x(), sizeof(Vector3f)), wi_y = strided(&wi[0].y(), sizeof(Vector3f)),
               wi_z = strided(&wi[0].z(), sizeof(Vector3f));
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> d{wi_x(first, count), wi_y(first, count), wi_z(first, count)};
        store(envmap_formula::image_point(from, d), first, count, uv, sin_theta);
    });
}

void envmap_radiance_n(size_t n, const Point2f* uv, const float* rgb, int width, int height, float scale, Color3f* out) {
    using Ints = xsimd::batch<int32_t, Arch>;
    if (n == 0) return;
    const auto u = strided(&uv[0].x(), sizeof(Point2f)), v = strided(&uv[0].y(), sizeof(Point2f));
    const auto texel = [&](const Floats& x, const Floats& y) {
        const Ints first = (xsimd::batch_cast<int32_t>(y) * Ints(width) + xsimd::batch_cast<int32_t>(x)) * Ints(3);
        return Vec3<Floats>{gather_at(rgb, first), gather_at(rgb + 1, first), gather_at(rgb + 2, first)};
    };
    // A NaN uv (from a NaN direction) is looked up at 0: floor and the
    // index conversion are undefined for it.
    const auto finite = [](const Floats& x) { return xsimd::select(xsimd::abs(x) < Floats(1e30f), x, Floats(0.0f)); };
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> L =
            envmap_formula::bilinear_lookup(Vec2<Floats>{finite(u(first, count)), finite(v(first, count))}, width, height, scale, texel);
        scatter(L.x, first, count, [&](size_t i, float c) { out[i][0] = c; });
        scatter(L.y, first, count, [&](size_t i, float c) { out[i][1] = c; });
        scatter(L.z, first, count, [&](size_t i, float c) { out[i][2] = c; });
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
