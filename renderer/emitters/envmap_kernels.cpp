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
    const envmap_formula::Linear to = linear_of(to_world), from = linear_of(from_world);
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec2<Floats> point{gather<float>(first, count, [&](size_t i) { return s[i].x(); }),
                                 gather<float>(first, count, [&](size_t i) { return s[i].y(); })};
        const auto d = envmap_formula::sampled_direction(point, u_offset, to, from);
        scatter(d.wi.x, first, count, [&](size_t i, float v) { wi[i].x() = v; });
        scatter(d.wi.y, first, count, [&](size_t i, float v) { wi[i].y() = v; });
        scatter(d.wi.z, first, count, [&](size_t i, float v) { wi[i].z() = v; });
        store(d.at, first, count, uv, sin_theta);
    });
}

void envmap_image_points_n(size_t n, const Vector3f* wi, const float* from_world, Point2f* uv, float* sin_theta) {
    const envmap_formula::Linear from = linear_of(from_world);
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> d{gather<float>(first, count, [&](size_t i) { return wi[i].x(); }),
                             gather<float>(first, count, [&](size_t i) { return wi[i].y(); }),
                             gather<float>(first, count, [&](size_t i) { return wi[i].z(); })};
        store(envmap_formula::image_point(from, d), first, count, uv, sin_theta);
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
