// A triangle mesh's area sampling (mesh_area_formulas.h, warp_formulas.h's
// triangle, area_direction_formulas.h) on batches of floats.
#include "renderer/core/simd_target.h"
#include "renderer/emitters/area_direction_formulas.h"
#include "renderer/emitters/mesh_area_kernels.h"
#include "renderer/shapes/mesh_area_formulas.h"
#include "renderer/warps/warp_formulas.h"

namespace wb::simd::WB_SIMD_ISA {

void mesh_area_samples_n(size_t n, const mesh_area::MeshArrays& mesh, const Point2f* u, const uint32_t* prim,
                         EmitterQuery* q, float* pdf) {
    if (n == 0) return;
    const Point3f& o = q[0].ref;
    const Vec3<Floats> ref{Floats(o.x()), Floats(o.y()), Floats(o.z())};
    const auto ux = strided(&u[0].x(), sizeof(Point2f)), uy = strided(&u[0].y(), sizeof(Point2f));
    using Ints = xsimd::batch<int32_t, Arch>;
    const StridedLanes<int32_t> prims = strided(reinterpret_cast<const int32_t*>(prim));  // read only when prim is given
    const float* cdf = mesh.cdf;
    const auto* corners = reinterpret_cast<const int32_t*>(mesh.triangles);
    const float* positions = mesh.positions[0].data();
    const float* normals = mesh.face_normals[0].data();
    // The three coordinates of the vectors at `index` of a float3 array.
    auto vectors_at = [](const float* xyz, const Ints& index) {
        const Ints at = index * Ints(3);
        return Vec3<Floats>{gather_at(xyz, at), gather_at(xyz, at + Ints(1)), gather_at(xyz, at + Ints(2))};
    };
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        // Per lane: its triangle's interval of the cdf (TriangleMesh::cdf_below), corners and normal.
        const Ints t = prim ? prims(first, count)
                            : xsimd::batch_cast<int32_t>(mesh_area::short_cdf_triangle(ux(first, count), cdf, mesh.triangle_count));
        const Floats lo = xsimd::select(xsimd::batch_cast<float>(t) == Floats(0.0f), Floats(0.0f),
                                        gather_at(cdf, xsimd::max(t - Ints(1), Ints(0))));
        const Floats hi = gather_at(cdf, t);
        auto corner = [&](int k) { return vectors_at(positions, gather_at(corners, t * Ints(3) + Ints(k))); };
        const Vec3<Floats> normal = vectors_at(normals, t);

        const Floats u1 = mesh_area::rescaled(ux(first, count), lo, hi);
        const Vec2<Floats> b = warp::formula::square_to_uniform_triangle(Vec2<Floats>{u1, uy(first, count)});
        const Vec3<Floats> p = mesh_area::interpolate(corner(0), corner(1), corner(2), b.x, b.y);
        const auto d = area_direction::toward(ref, p, normal, Floats(mesh.area_density));

        scatter(d.distance, first, count, [&](size_t i, float x) { q[i].distance = x; });
        scatter(d.pdf, first, count, [&](size_t i, float x) { pdf[i] = x; });
        // At distance 0 the one-query sample leaves wi, p and n as they were
        // (no lane at 0: every lane is written).
        const bool every_distance_positive = xsimd::all(d.distance > Floats(0.0f));
        auto put = [&](const Vec3<Floats>& v, Vector3f EmitterQuery::*field) {
            auto keeps = [&](size_t i) { return every_distance_positive || q[i].distance > 0.0f; };
            scatter(v.x, first, count, [&](size_t i, float x) { if (keeps(i)) (q[i].*field).x() = x; });
            scatter(v.y, first, count, [&](size_t i, float y) { if (keeps(i)) (q[i].*field).y() = y; });
            scatter(v.z, first, count, [&](size_t i, float z) { if (keeps(i)) (q[i].*field).z() = z; });
        };
        put(d.wi, &EmitterQuery::wi);
        put(p, &EmitterQuery::p);
        put(normal, &EmitterQuery::n);
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
