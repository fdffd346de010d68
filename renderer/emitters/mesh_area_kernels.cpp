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
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        auto lanes = [&](auto&& get) { return gather<float>(first, count, get); };
        // Per lane: its triangle's interval of the cdf (TriangleMesh::cdf_below), corners and normal.
        const Floats lo = lanes([&](size_t i) { return prim[i] == 0 ? 0.0f : mesh.cdf[prim[i] - 1]; });
        const Floats hi = lanes([&](size_t i) { return mesh.cdf[prim[i]]; });
        auto of_triangle = [&](auto&& vector_of) {
            return Vec3<Floats>{lanes([&](size_t i) { return vector_of(prim[i]).x(); }),
                                lanes([&](size_t i) { return vector_of(prim[i]).y(); }),
                                lanes([&](size_t i) { return vector_of(prim[i]).z(); })};
        };
        auto corner = [&](int k) { return of_triangle([&](uint32_t t) -> const Point3f& { return mesh.positions[mesh.triangles[t][k]]; }); };
        const Vec3<Floats> normal = of_triangle([&](uint32_t t) -> const Normal3f& { return mesh.face_normals[t]; });

        const Floats u1 = mesh_area::rescaled(ux(first, count), lo, hi);
        const Vec2<Floats> b = warp::formula::square_to_uniform_triangle(Vec2<Floats>{u1, uy(first, count)});
        const Vec3<Floats> p = mesh_area::interpolate(corner(0), corner(1), corner(2), b.x, b.y);
        const auto d = area_direction::toward(ref, p, normal, Floats(mesh.area_density));

        scatter(d.distance, first, count, [&](size_t i, float x) { q[i].distance = x; });
        scatter(d.pdf, first, count, [&](size_t i, float x) { pdf[i] = x; });
        // At distance 0 the one-query sample leaves wi, p and n as they were.
        auto put = [&](const Vec3<Floats>& v, Vector3f EmitterQuery::*field) {
            scatter(v.x, first, count, [&](size_t i, float x) { if (q[i].distance > 0.0f) (q[i].*field).x() = x; });
            scatter(v.y, first, count, [&](size_t i, float y) { if (q[i].distance > 0.0f) (q[i].*field).y() = y; });
            scatter(v.z, first, count, [&](size_t i, float z) { if (q[i].distance > 0.0f) (q[i].*field).z() = z; });
        };
        put(d.wi, &EmitterQuery::wi);
        put(p, &EmitterQuery::p);
        put(normal, &EmitterQuery::n);
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
