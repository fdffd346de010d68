#include "renderer/shapes/convex_mesh.h"

#include "renderer/core/one_lane.h"
#include "renderer/shapes/convex_sight_kernels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace wb {
namespace {

using EdgeKey = std::array<float, 6>;

// An edge by the positions of its ends, in a fixed order (a cube's faces
// have vertices of their own: the indices of two faces never meet).
EdgeKey edge_key(const Point3f& a, const Point3f& b) {
    const EdgeKey ab{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()}, ba{b.x(), b.y(), b.z(), a.x(), a.y(), a.z()};
    return std::min(ab, ba);
}

// Normals within this of each other (in cosine) belong to one face.
constexpr float Coplanar = 1e-5f;

// The triangles of each edge, by position.
std::map<EdgeKey, std::vector<size_t>> triangles_of_edges(const MeshData& m) {
    std::map<EdgeKey, std::vector<size_t>> out;
    for (size_t i = 0; i < m.triangles.size(); ++i) {
        const auto& t = m.triangles[i];
        for (int k = 0; k < 3; ++k) out[edge_key(m.positions[t[k]], m.positions[t[(k + 1) % 3]])].push_back(i);
    }
    return out;
}

}  // namespace

std::optional<ConvexMeshSight> ConvexMeshSight::of(const TriangleMesh& mesh) {
    if (mesh.has_vertex_normals() || mesh.triangle_count() > MaxTriangles) return std::nullopt;
    const MeshData& m = mesh.data();
    ConvexMeshSight sight;
    convex_sight::Hull& hull = sight.hull_;
    hull.diagonal = mesh.bbox().extents().norm();
    const float tolerance = 1e-6f * hull.diagonal;
    std::vector<convex_sight::Plane> planes;  // one per triangle
    for (size_t i = 0; i < m.triangles.size(); ++i) {
        const convex_sight::Plane plane{simd::one_lane(mesh.face_normals()[i]), simd::one_lane(m.positions[m.triangles[i][0]])};
        for (const Point3f& v : m.positions)
            if (convex_sight::height(plane, simd::one_lane(v)) > tolerance) return std::nullopt;
        planes.push_back(plane);
        const bool new_face = std::none_of(hull.faces.begin(), hull.faces.end(), [&](const convex_sight::Plane& f) {
            return simd::dot(f.n, plane.n) >= 1.0f - Coplanar;
        });
        if (new_face) hull.faces.push_back(plane);
    }
    for (size_t i = 0; i < planes.size(); ++i)
        for (size_t j = i + 1; j < planes.size(); ++j) {
            const float c = simd::dot(planes[i].n, planes[j].n);
            if (c < 1.0f - Coplanar) sight.largest_cosine_ = std::max(sight.largest_cosine_, c);
        }
    hull.closed = true;
    for (const auto& [key, triangles] : triangles_of_edges(m)) {
        hull.closed = hull.closed && triangles.size() == 2;
        if (triangles.size() != 1) continue;
        const Point3f a(key[0], key[1], key[2]), b(key[3], key[4], key[5]);
        hull.borders.push_back({simd::one_lane(a), simd::one_lane((b - a).normalized())});
    }
    return sight;
}

// Every triangle's plane supports the hull H of the vertices (H lies on
// or behind it), and the mesh lies on H's boundary. For x = ref + s (p - ref),
// 0 <= s < 1, the points of the ray before p:
// - p facing ref, n . (ref - p) > 0: n . (x - p) = (1 - s) n . (ref - p) > 0,
//   x is strictly in front of a supporting plane of H, so outside H and off
//   the mesh.
// - ref strictly behind every face's plane (inside H, or below an open
//   mesh such as the pyramid without its base): for each triangle G,
//   h_G(x) = (1 - s) h_G(ref) + s h_G(p) < 0 since h_G(ref) < 0 and
//   h_G(p) <= 0 (p in H): x is on no triangle.
// - p facing away (n . (ref - p) < 0) from ref outside H (in front of some
//   plane), the mesh closed (it is all of H's boundary): the ray enters H
//   before p, through a triangle facing ref; p's own faces away, so the two
//   are not coplanar. (p on the silhouette itself, where the ray may enter
//   H at p, has measure zero.)
// Rounding: a float p lies within ~1e-7 of its triangle, the planes allow
// vertices 1e-6 of the diagonal in front, and a ray's hit is rounded too: on
// a crease the ray may find either face (Embree's watertight test includes
// the edge in both). The claims are made only farther from every crease,
// and farther from edge-on, than rounding reaches (the samples within are
// ~1e-4 of a cube's; tests/renderer/shapes/test_convex_mesh.cpp casts the
// rays anyway, 0 of 10^6 differ).
ConvexMeshSight::Sight ConvexMeshSight::sight(const Point3f& ref, const Point3f& p, const Normal3f& n) const {
    const auto from = simd::one_lane(ref);
    const auto v = convex_sight::sight(hull_, from, convex_sight::outside(hull_, from), simd::one_lane(p), simd::one_lane(n));
    return Sight(int(convex_sight::sight_code(v)));
}

void ConvexMeshSight::sights_n(size_t n, const Point3f& ref, const Point3f* p, const Normal3f* normal, size_t stride,
                               Sight* out) const {
    const bool ref_outside = convex_sight::outside(hull_, simd::one_lane(ref));
    WB_SIMD_CALL(convex_sights_n, n, hull_, ref, ref_outside, p, normal, stride, out);
}

}  // namespace wb
