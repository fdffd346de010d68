// What a convex triangle mesh proves about visibility without a ray: whether
// a point on it is the first surface of the mesh along the ray from a
// reference point, or lies behind another of its faces. The emitter checks
// use it for the correct cube and pyramid lights in place of shadow rays
// (validation/checks/emitter_checks.cpp); the renderer does not.
#pragma once

#include "renderer/shapes/convex_sight_formulas.h"
#include "renderer/shapes/mesh.h"

#include <optional>
#include <vector>

namespace wb {

class ConvexMeshSight {
public:
    // Null unless the mesh is small (at most MaxTriangles: sight() costs
    // a few operations per triangle), flat-shaded (a sample's normal is its
    // triangle's) and convex: every vertex on or behind the plane of every
    // triangle, n . (v - a) <= 1e-6 of the bounding box's diagonal, n being
    // the triangle's stored normal (so a mesh with flipped normals is not).
    static constexpr size_t MaxTriangles = 64;
    static std::optional<ConvexMeshSight> of(const TriangleMesh& mesh);

    using Sight = convex_sight::Sight;
    // The sight of point p, on a triangle of the mesh with unit normal n,
    // from ref (convex_mesh.cpp has the proof). Unknown near a crease (an
    // edge between faces that are not coplanar, or a border), within
    // 1e-5 (diagonal + |ref - p|), where a ray decides the tie between the
    // two faces by rounding (a sample exactly on a cube's corner was found
    // on the face beside it), and seen within 1e-3 of edge-on (cosine).
    Sight sight(const Point3f& ref, const Point3f& p, const Normal3f& n) const;
    // sight() of n points from one ref, in SIMD batches: point i and its
    // normal at byte i * stride of p and of normal (fields of an array of
    // structures).
    void sights_n(size_t n, const Point3f& ref, const Point3f* p, const Normal3f* normal, size_t stride, Sight* out) const;

    // Every edge (by its end points' positions) is shared by exactly two
    // triangles: the mesh is the whole boundary of its convex hull.
    bool closed() const { return hull_.closed; }
    // The largest cosine between the normals of two triangles that are not
    // coplanar (normals within 1e-5 in cosine count as one face); -1 for a
    // single face.
    float largest_cosine_between_faces() const { return largest_cosine_; }

private:
    convex_sight::Hull hull_;
    float largest_cosine_ = -1.0f;
};

}  // namespace wb
