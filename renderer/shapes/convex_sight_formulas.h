// What convexity proves about a point of a convex mesh seen from a
// reference point (the proof is beside ConvexMeshSight::sight, in
// convex_mesh.cpp), written once over the lane type F (renderer/core/simd.h):
// ConvexMeshSight::sight is the one-lane case, convex_sight_kernels.cpp the
// batches of the emitter checks' samples. Each product and sum is in the
// order of the Eigen expressions it replaced (n.dot(x - a), norm(), cross()).
#pragma once

#include "renderer/core/simd.h"

#include <cstdint>
#include <vector>

namespace wb::convex_sight {

using simd::Vec3;

enum class Sight : uint8_t {
    FirstSurface,     // no point of the mesh on the ray from ref before p
    BehindOtherFace,  // a triangle facing ref crosses the ray before p
    Unknown,          // nothing proved: cast the ray
};

struct Plane {
    Vec3<float> n;  // unit normal
    Vec3<float> a;  // a vertex of the face
};

struct Line {
    Vec3<float> a;     // an end
    Vec3<float> unit;  // along the edge
};

// The mesh as the proof reads it.
struct Hull {
    std::vector<Plane> faces;   // one per plane (coplanar triangles: the first one's)
    std::vector<Line> borders;  // edges of one triangle only (an open mesh's rim)
    float diagonal = 0.0f;      // of the bounding box
    bool closed = false;        // every edge shared by two triangles
};

template <class F>
Vec3<F> splat(const Vec3<float>& v) {
    return {F(v.x), F(v.y), F(v.z)};
}

// n . (x - a): positive in front of the plane.
template <class F>
F height(const Plane& g, const Vec3<F>& x) {
    return simd::dot(splat<F>(g.n), x - splat<F>(g.a));
}

template <class F>
F squared_distance(const Line& l, const Vec3<F>& x) {
    return simd::squared_norm(simd::cross(x - splat<F>(l.a), splat<F>(l.unit)));
}

// Whether ref is in front of (or on) some face's plane: outside the hull,
// or beside an open mesh. One value for every sample from ref.
inline bool outside(const Hull& h, const Vec3<float>& ref) {
    for (const Plane& g : h.faces)
        if (!(height(g, ref) < 0.0f)) return true;
    return false;
}

// A crease between p's face F and a face G: p in G's plane at distance
// delta from the crease has height h_G(p) = -delta sin(angle between the
// planes) >= -delta, so every p within `band` of one has h_G(p) >= -band
// (and so do a few more, near a vertex or a flat crease: they get the ray
// too). F itself (p's height ~1e-7 on it) is the one face such a p should
// have. A border edge (an open mesh's) by its distance.
template <class F>
auto near_crease(const Hull& h, const Vec3<F>& p, const F& band) {
    using Mask = decltype(F() < F());
    Mask one_face(false), two_faces(false);
    for (const Plane& g : h.faces) {
        const Mask near = height(g, p) >= -band;
        two_faces = two_faces || (one_face && near);
        one_face = one_face || near;
    }
    Mask crease = !one_face || two_faces;
    for (const Line& l : h.borders) crease = crease || squared_distance(l, p) <= band * band;
    return crease;
}

template <class F>
struct Verdict {
    decltype(F() < F()) first_surface, behind_other_face;  // neither: Unknown
};

// The sight of p (on a face with unit normal n) from ref, ref_outside being
// outside(h, ref): Unknown within 1e-5 (diagonal + |ref - p|) of a crease,
// where a ray decides the tie between two faces by rounding, and within
// 1e-3 of edge-on (cosine).
template <class F>
Verdict<F> sight(const Hull& h, const Vec3<F>& ref, bool ref_outside, const Vec3<F>& p, const Vec3<F>& n) {
    using Mask = decltype(F() < F());
    const Vec3<F> to_ref = ref - p;
    const F distance = simd::sqrt(simd::squared_norm(to_ref)), facing = simd::dot(n, to_ref);
    const Mask unknown =
        !(simd::abs(facing) > F(1e-3f) * distance) || near_crease(h, p, F(1e-5f) * (F(h.diagonal) + distance));
    const Mask toward = facing > F(0.0f), beside = Mask(ref_outside);
    return {!unknown && (toward || !beside), !unknown && !toward && beside && Mask(h.closed) && facing < F(0.0f)};
}

// The verdict as the Sight's number, a lane value.
template <class F>
F sight_code(const Verdict<F>& v) {
    return simd::select(v.first_surface, F(float(Sight::FirstSurface)),
                        simd::select(v.behind_other_face, F(float(Sight::BehindOtherFace)), F(float(Sight::Unknown))));
}

}  // namespace wb::convex_sight
