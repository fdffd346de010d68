#include "renderer/shapes/convex_mesh.h"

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
    sight.diagonal_ = mesh.bbox().extents().norm();
    const float tolerance = 1e-6f * sight.diagonal_;
    std::vector<Plane> planes;  // one per triangle
    for (size_t i = 0; i < m.triangles.size(); ++i) {
        const Plane plane{mesh.face_normals()[i], m.positions[m.triangles[i][0]]};
        for (const Point3f& v : m.positions)
            if (plane.height(v) > tolerance) return std::nullopt;
        planes.push_back(plane);
        const bool new_face = std::none_of(sight.faces_.begin(), sight.faces_.end(),
                                           [&](const Plane& f) { return f.n.dot(plane.n) >= 1.0f - Coplanar; });
        if (new_face) sight.faces_.push_back(plane);
    }
    for (size_t i = 0; i < planes.size(); ++i)
        for (size_t j = i + 1; j < planes.size(); ++j) {
            const float c = planes[i].n.dot(planes[j].n);
            if (c < 1.0f - Coplanar) sight.largest_cosine_ = std::max(sight.largest_cosine_, c);
        }
    sight.closed_ = true;
    for (const auto& [key, triangles] : triangles_of_edges(m)) {
        sight.closed_ = sight.closed_ && triangles.size() == 2;
        if (triangles.size() != 1) continue;
        const Point3f a(key[0], key[1], key[2]), b(key[3], key[4], key[5]);
        sight.borders_.push_back({a, (b - a).normalized()});
    }
    return sight;
}

// A crease between p's face F and a face G: p in H at distance delta from
// it has height h_G(p) = -delta sin(angle between the planes) >= -delta, so
// every p within `band` of one has h_G(p) >= -band (and so do a few more,
// near a vertex or a flat crease: they get the ray too). F itself (p's
// height ~1e-7 on it) is the one face such a p should have; the triangles
// of one face share its plane (a cube face's diagonal is no crease: either
// normal is the sample's). A border edge (an open mesh's) by its distance.
bool ConvexMeshSight::near_crease(const Point3f& p, float band) const {
    int faces_near = 0;
    for (const Plane& g : faces_) faces_near += g.height(p) >= -band;
    if (faces_near != 1) return true;
    for (const Line& l : borders_)
        if (l.squared_distance(p) <= band * band) return true;
    return false;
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
    const Vector3f to_ref = ref - p;
    const float distance = to_ref.norm(), facing = n.dot(to_ref);
    if (!(std::abs(facing) > 1e-3f * distance) || near_crease(p, 1e-5f * (diagonal_ + distance))) return Sight::Unknown;
    if (facing > 0.0f) return Sight::FirstSurface;
    const bool outside = std::any_of(faces_.begin(), faces_.end(), [&](const Plane& g) { return !(g.height(ref) < 0.0f); });
    if (!outside) return Sight::FirstSurface;
    return closed_ && facing < 0.0f ? Sight::BehindOtherFace : Sight::Unknown;
}

}  // namespace wb
