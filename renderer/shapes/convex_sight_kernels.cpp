// A convex mesh's sight (convex_sight_formulas.h) on batches of floats.
#include "renderer/core/simd_target.h"
#include "renderer/shapes/convex_sight_kernels.h"

namespace wb::simd::WB_SIMD_ISA {

void convex_sights_n(size_t n, const convex_sight::Hull& hull, const Point3f& ref, bool ref_outside, const Point3f* p,
                     const Normal3f* normal, size_t stride, convex_sight::Sight* out) {
    using convex_sight::Sight;
    if (n == 0) return;
    const Vec3<Floats> from{Floats(ref.x()), Floats(ref.y()), Floats(ref.z())};
    const auto px = strided(&p[0].x(), stride), py = strided(&p[0].y(), stride), pz = strided(&p[0].z(), stride);
    const auto nx = strided(&normal[0].x(), stride), ny = strided(&normal[0].y(), stride),
               nz = strided(&normal[0].z(), stride);
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const auto v = convex_sight::sight(hull, from, ref_outside, Vec3<Floats>{px(first, count), py(first, count), pz(first, count)},
                                           Vec3<Floats>{nx(first, count), ny(first, count), nz(first, count)});
        scatter(convex_sight::sight_code(v), first, count, [&](size_t i, float c) { out[i] = Sight(int(c)); });
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
