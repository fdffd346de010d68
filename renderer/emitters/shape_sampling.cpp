#include "renderer/emitters/shape_sampling.h"

#include "renderer/core/one_lane.h"
#include "renderer/emitters/area_direction_formulas.h"
#include "renderer/emitters/mesh_area_kernels.h"
#include "renderer/emitters/sphere_cone_formulas.h"
#include "renderer/emitters/sphere_cone_kernels.h"
#include "renderer/shapes/mesh.h"
#include "renderer/shapes/mesh_area_formulas.h"
#include "renderer/shapes/sphere.h"

#include <algorithm>
#include <typeinfo>
#include <vector>

namespace wb {
namespace {

// Area density -> solid-angle density at q.ref (area_direction_formulas.h, one lane).
float area_to_solid_angle(const EmitterQuery& q, float pdf_area) {
    return area_direction::solid_angle_density(pdf_area, q.distance, simd::one_lane(q.n), simd::one_lane(q.wi));
}

// A point by area and the direction toward it (area_direction_formulas.h,
// one lane). At distance 0 only q.distance is set.
float sample_area(const Shape& shape, EmitterQuery& q, const Point2f& u) {
    const PositionSample s = shape.sample_position(u);
    const auto d = area_direction::toward(simd::one_lane(q.ref), simd::one_lane(s.p), simd::one_lane(s.n), s.pdf);
    q.distance = d.distance;
    if (!(q.distance > 0.0f)) return 0.0f;
    q.wi = simd::eigen_vector(d.wi);
    q.p = s.p;
    q.n = s.n;
    return d.pdf;
}

// The mesh whose area sampling may run the batched kernels: this very class
// (not a variant overriding sample_position, the zoo's triangle choice,
// whose own code must be what is tested), flat-shaded (a sample's normal is
// its triangle's).
const TriangleMesh* batchable_mesh(const Shape& shape) {
    const auto* mesh = dynamic_cast<const TriangleMesh*>(&shape);
    if (!mesh || typeid(*mesh) != typeid(TriangleMesh) || mesh->has_vertex_normals()) return nullptr;
    return mesh;
}

// The mesh's n samples from one ref (mesh_area_kernels.h): each query's
// triangle found in the kernel for a short cdf, else by its binary search
// first.
void sample_mesh_n(const TriangleMesh& mesh, size_t n, EmitterQuery* q, const Point2f* u, float* pdf) {
    thread_local std::vector<uint32_t> prim;
    const uint32_t* triangles = nullptr;
    if (mesh.area_cdf().size() > mesh_area::ShortCdf) {
        prim.resize(n);
        for (size_t i = 0; i < n; ++i) prim[i] = mesh.triangle_of(u[i].x());
        triangles = prim.data();
    }
    const mesh_area::MeshArrays arrays{mesh.area_cdf().data(), mesh.data().triangles.data(), mesh.data().positions.data(),
                                       mesh.face_normals().data(), mesh.area_cdf().size(), mesh.area_density()};
    WB_SIMD_CALL(mesh_area_samples_n, n, arrays, u, triangles, q, pdf);
}

// Where ref is for the sphere's rule: its squared distance to the centre
// against r^2 (1 + 1e-4), at or below which the cone is not used (inside,
// on, or a hair outside, where the cone degenerates) and area sampling is.
struct SpherePosition {
    Vector3f to_center;
    float d2, r2;
    bool outside_cone_threshold() const { return !(d2 <= r2 * (1.0f + 1e-4f)); }
};

SpherePosition sphere_position(const Sphere& sphere, const Point3f& ref) {
    const Vector3f to_center = sphere.center() - ref;
    return {to_center, to_center.squaredNorm(), sphere.radius() * sphere.radius()};
}

// The cone of directions from ref toward a sphere that ref lies outside of
// (sphere_cone_formulas.h).
std::optional<sphere_cone::Cone> visible_cone(const Sphere& sphere, const Point3f& ref) {
    const SpherePosition where = sphere_position(sphere, ref);
    // Inside (or on) the sphere every direction sees it: no cone.
    if (!where.outside_cone_threshold()) return std::nullopt;
    const float d = std::sqrt(where.d2), inv_d = 1.0f / d;
    const float sin2_max = where.r2 * inv_d * inv_d;
    const float cos_max = std::sqrt(1.0f - sin2_max);
    const Frame frame(where.to_center * inv_d);
    return sphere_cone::Cone{simd::one_lane(ref), simd::one_lane(sphere.center()), simd::one_lane(frame.s),
                             simd::one_lane(frame.t), simd::one_lane(frame.n), d, sphere.radius(),
                             sin2_max / (1.0f + cos_max), sphere.flip_normals()};
}

// Its solid-angle density, 1 / (2 pi (1 - cos theta_max)): the same for every direction.
float cone_pdf(const sphere_cone::Cone& cone) { return 1.0f / (2.0f * Pi * cone.one_minus_cos_max); }

// The one-lane case of the cone's formula (the renderer's sample).
float sample_cone(const sphere_cone::Cone& cone, EmitterQuery& q, const Point2f& u) {
    const sphere_cone::Sample<float> s = sphere_cone::sample(cone, simd::one_lane(u));
    q.wi = simd::eigen_vector(s.wi);
    q.p = simd::eigen_vector(s.p);
    q.n = simd::eigen_vector(s.n);
    q.distance = s.distance;
    return cone_pdf(cone);
}

}  // namespace

ShapeDirectionSampler::ShapeDirectionSampler(const Shape& shape)
    : shape_(shape), sphere_(dynamic_cast<const Sphere*>(&shape)), mesh_(batchable_mesh(shape)) {}

float ShapeDirectionSampler::sample(EmitterQuery& q, const Point2f& u) const {
    if (sphere_)
        if (const auto cone = visible_cone(*sphere_, q.ref)) return sample_cone(*cone, q, u);
    return sample_area(shape_, q, u);
}

void ShapeDirectionSampler::sample_n(size_t n, EmitterQuery* q, const Point2f* u, float* pdf) const {
    // One cone for the whole batch when its queries share one reference
    // point (the checks' case), or a flat mesh's area sampling in batches;
    // otherwise one sample() per query.
    auto one_ref = [&] { return std::all_of(q, q + n, [&](const EmitterQuery& e) { return e.ref == q[0].ref; }); };
    const bool batch = n > 1 && (sphere_ || mesh_) && one_ref();
    if (batch && mesh_) return sample_mesh_n(*mesh_, n, q, u, pdf);
    const auto cone = batch && sphere_ ? visible_cone(*sphere_, q[0].ref) : std::nullopt;
    if (!cone) {
        for (size_t i = 0; i < n; ++i) pdf[i] = sample(q[i], u[i]);
        return;
    }
    WB_SIMD_CALL(sphere_cone_samples_n, n, *cone, u, q);
    std::fill(pdf, pdf + n, cone_pdf(*cone));
}

// A sphere's sample is the first point of the sphere along its ray:
// - From beyond the cone threshold, sample_cone() returns the nearer root t0
//   of |ref + t wi - c|^2 = r^2 (t = along - sqrt(r^2 - off_axis^2)). A line
//   meets a sphere in at most two points, t0 <= t1, so no point of the
//   sphere lies on the ray before t0.
// - From strictly inside (d^2 < r^2), area sampling: f(t) = |ref + t wi - c|^2
//   is a convex quadratic with f(0) < r^2 and f(t*) = r^2 at the sampled
//   point, so f < r^2 on [0, t*): the ray stays inside the ball until it
//   reaches the point (the convexity of the ball).
// - In the shell r^2 <= d^2 <= r^2 (1 + 1e-4) area sampling draws points of
//   the far side from outside, which the near side hides: no such claim.
bool ShapeDirectionSampler::samples_first_surface(const Point3f& ref) const {
    if (!sphere_) return false;
    const SpherePosition where = sphere_position(*sphere_, ref);
    return where.outside_cone_threshold() || where.d2 < where.r2;
}

float ShapeDirectionSampler::pdf(const EmitterQuery& q) const {
    if (sphere_)
        if (const auto cone = visible_cone(*sphere_, q.ref)) return cone_pdf(*cone);
    return area_to_solid_angle(q, shape_.pdf_position());
}

}  // namespace wb
