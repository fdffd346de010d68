// The sphere light's cone sampling (sphere_cone_formulas.h) on batches of floats.
#include "renderer/core/simd_target.h"
#include "renderer/emitters/sphere_cone_formulas.h"
#include "renderer/emitters/sphere_cone_kernels.h"

namespace wb::simd::WB_SIMD_ISA {

void sphere_cone_samples_n(size_t n, const sphere_cone::Cone& cone, const Point2f* u, EmitterQuery* q) {
    if (n == 0) return;
    const auto ux = strided(&u[0].x(), sizeof(Point2f)), uy = strided(&u[0].y(), sizeof(Point2f));
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const auto s = sphere_cone::sample(cone, Vec2<Floats>{ux(first, count), uy(first, count)});
        auto put = [&](const Vec3<Floats>& v, Vector3f EmitterQuery::*field) {
            scatter(v.x, first, count, [&](size_t i, float x) { (q[i].*field).x() = x; });
            scatter(v.y, first, count, [&](size_t i, float y) { (q[i].*field).y() = y; });
            scatter(v.z, first, count, [&](size_t i, float z) { (q[i].*field).z() = z; });
        };
        put(s.wi, &EmitterQuery::wi);
        put(s.p, &EmitterQuery::p);
        put(s.n, &EmitterQuery::n);
        scatter(s.distance, first, count, [&](size_t i, float d) { q[i].distance = d; });
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
