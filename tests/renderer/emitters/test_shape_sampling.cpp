#include "renderer/core/sampler.h"
#include "renderer/core/simd_isa.h"
#include "renderer/emitters/area.h"
#include "renderer/emitters/shape_sampling.h"
#include "renderer/emitters/zoo/zoo.h"
#include "renderer/shapes/accel.h"
#include "renderer/shapes/mesh_area_formulas.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wb {
namespace {

// How many of n samples from ref a ray finds behind another point of the
// sphere (its first hit nearer than the sampled point, or facing elsewhere).
int hidden_samples(const Sphere& sphere, const Point3f& ref, int n) {
    const AreaEmitter emitter(sphere, Color3f(1, 1, 1));
    const Accel accel({&sphere});
    Sampler sampler(1, 7);
    sampler.start_stream(0);
    int hidden = 0;
    for (int i = 0; i < n; ++i) {
        EmitterQuery q(ref);
        if (!(emitter.sample(q, sampler.next_2d()).pdf > 0)) continue;
        Intersection its;
        const bool hit = accel.intersect(Ray3f(q.ref, q.wi, 0.0f, q.distance * 1.0001f), its);
        if (!hit || its.t < q.distance * 0.9999f || its.shading.n.dot(q.n) < 0.999f) ++hidden;
    }
    return hidden;
}

TEST(ShapeSampling, SphereSamplesAreTheFirstSurfaceWhereClaimed) {
    const Sphere sphere(Point3f(0.1f, -0.2f, 0.3f), 0.5f, false);
    const ShapeDirectionSampler sampler(sphere);
    const Point3f far = sphere.center() + Vector3f(6, 7, 8), close = sphere.center() + Vector3f(0.3f, 0.4f, 0.5f);
    const Point3f inside = sphere.center() + Vector3f(0.1f, 0.2f, -0.15f);
    // A hair outside (within the cone threshold): area sampling from outside.
    const Point3f shell = sphere.center() + Vector3f(0, 0, 0.5f * 1.00002f);
    for (const Point3f& ref : {far, close, inside}) {
        EXPECT_TRUE(sampler.samples_first_surface(ref));
        EXPECT_EQ(hidden_samples(sphere, ref, 20000), 0);
    }
    EXPECT_FALSE(sampler.samples_first_surface(shell));
    EXPECT_GT(hidden_samples(sphere, shell, 2000), 500);  // the far half, behind the near one
}

// How far a batch's samples may be from the one-query samples: 0, bit for
// bit, or the last bits that xsimd's sin/cos change (the sphere's cone).
struct BatchTolerance {
    float direction = 0, point = 0, normal = 0, relative_distance = 0;
};

// n queries from ref, in a batch (at the instruction set in force) and one
// at a time: the same density, and every other field within `tolerance`
// (the weight exactly, but where a tolerated sample is edge-on: its sign
// test there rounds).
void expect_batch_is_one_at_a_time(const Emitter& emitter, const Point3f& ref, const std::vector<Point2f>& u,
                                   const std::string& what, const BatchTolerance& tolerance = {}) {
    const size_t n = u.size();
    std::vector<EmitterQuery> q(n, EmitterQuery(ref));
    std::vector<EmitterSample> s(n);
    emitter.sample_n(n, q.data(), u.data(), s.data());
    for (size_t i = 0; i < n; ++i) {
        EmitterQuery one(ref);
        const EmitterSample expected = emitter.sample(one, u[i]);
        ASSERT_EQ(s[i].pdf, expected.pdf) << what << " sample " << i;
        ASSERT_LE((q[i].wi - one.wi).norm(), tolerance.direction) << what << " sample " << i;
        ASSERT_LE((q[i].p - one.p).norm(), tolerance.point) << what << " sample " << i;
        ASSERT_LE((q[i].n - one.n).norm(), tolerance.normal) << what << " sample " << i;
        ASSERT_LE(std::abs(q[i].distance - one.distance), tolerance.relative_distance * one.distance) << what << " sample " << i;
        if (tolerance.direction == 0 || std::abs(one.n.dot(one.wi)) > 1e-3f)
            ASSERT_TRUE((s[i].weight == expected.weight).all()) << what << " sample " << i;
    }
}

// The batched sample (the cone in SIMD at every width the CPU has) is the
// one-query sample lane for lane, to the last bits that xsimd's sin/cos
// change: the same density, directions and points within 1e-6, the same
// weight wherever the sample is not edge-on.
TEST(ShapeSampling, BatchedSphereSamplesAreTheOneAtATimeSamples) {
    const Sphere sphere(Point3f(0.1f, -0.2f, 0.3f), 0.5f, false);
    const AreaEmitter emitter(sphere, Color3f(1, 2, 4));
    std::vector<Point2f> u(1003);  // a short last group at every width
    Sampler sampler(1, 9);
    sampler.start_stream(0);
    for (Point2f& v : u) v = sampler.next_2d();
    for (const Point3f& ref : {Point3f(6, 7, 8), Point3f(0.4f, 0.2f, 0.8f)})
        for (const simd::Isa isa : simd::available_isas()) {
            const simd::ScopedIsa forced(isa);
            expect_batch_is_one_at_a_time(emitter, ref, u, simd::to_string(isa), {1e-6f, 1e-6f, 2e-6f, 1e-6f});
        }
}

// The emitter checks' pyramid (four faces of areas differing by ~3) and a
// tilted cube, flat-shaded.
MeshData pyramid_data() {
    MeshData m;
    m.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}, {0.25f, 0.15f, 0.2f}};
    m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    return m;
}
MeshOptions tilted() {
    MeshOptions options;
    options.to_world = Transform::rotate(Vector3f(1, 2, 3), 37.0f) * Transform::scale(Vector3f::Constant(0.5f));
    return options;
}

// A bumpy 6 x 6 height field (72 triangles of many areas): a cdf longer
// than the kernel's entry-by-entry search (mesh_area::ShortCdf), searched
// per query before the kernel.
MeshData terrain_data() {
    MeshData m;
    for (int y = 0; y <= 6; ++y)
        for (int x = 0; x <= 6; ++x) m.positions.push_back({x / 6.0f, y / 6.0f, 0.3f * std::sin(1.7f * x + 2.3f * y)});
    for (uint32_t y = 0; y < 6; ++y)
        for (uint32_t x = 0; x < 6; ++x) {
            const uint32_t a = y * 7 + x;
            m.triangles.push_back({a, a + 1, a + 8});
            m.triangles.push_back({a, a + 8, a + 7});
        }
    return m;
}

std::vector<Point2f> variates(size_t n) {
    std::vector<Point2f> u(n);
    Sampler sampler(1, 11);
    sampler.start_stream(0);
    for (Point2f& v : u) v = sampler.next_2d();
    // The ends of the cdf and of the triangle's square.
    u[0] = Point2f(0, 0), u[1] = Point2f(OneMinusEpsilon, OneMinusEpsilon), u[2] = Point2f(0.5f, 0);
    return u;
}

// A flat mesh's area sampling in batches (mesh_area_kernels.cpp, every
// width the CPU has) is its one-query sample bit for bit: only +, -, *, /
// and sqrt, in the scalar code's order.
TEST(ShapeSampling, BatchedMeshSamplesAreTheOneAtATimeSamples) {
    const std::vector<Point2f> u = variates(1003);  // a short last group at every width
    const TriangleMesh pyramid(pyramid_data(), MeshOptions{}, "pyramid", SourceLocation{});
    const TriangleMesh cube(make_cube(), tilted(), "cube", SourceLocation{});
    const TriangleMesh terrain(terrain_data(), MeshOptions{}, "terrain", SourceLocation{});
    ASSERT_GT(terrain.area_cdf().size(), mesh_area::ShortCdf);
    for (const TriangleMesh* mesh : {&pyramid, &cube, &terrain}) {
        const AreaEmitter emitter(*mesh, Color3f(1, 2, 4));
        for (const Point3f& ref : {Point3f(6, 7, 8), Point3f(0.1f, 0.2f, -0.15f), Point3f(0.4f, -0.9f, 0.3f)})
            for (const simd::Isa isa : simd::available_isas()) {
                const simd::ScopedIsa forced(isa);
                expect_batch_is_one_at_a_time(emitter, ref, u, mesh->to_string() + " " + simd::to_string(isa));
            }
    }
}

// The zoo's triangle choice overrides sample_position: a batch of its light
// runs that override (one query at a time), so the defect stays visible.
TEST(ShapeSampling, BatchedZooMeshSamplesRunItsOwnTriangleChoice) {
    const std::vector<Point2f> u = variates(1003);
    const auto buggy = emitter_zoo::mesh_uniform_triangle_choice().make_shape(pyramid_data(), MeshOptions{});
    const TriangleMesh correct(pyramid_data(), MeshOptions{}, "pyramid", SourceLocation{});
    const AreaEmitter buggy_light(*buggy, Color3f(1, 2, 4)), correct_light(correct, Color3f(1, 2, 4));
    const Point3f ref(6, 7, 8);
    for (const simd::Isa isa : simd::available_isas()) {
        const simd::ScopedIsa forced(isa);
        expect_batch_is_one_at_a_time(buggy_light, ref, u, simd::to_string(isa));
    }
    std::vector<EmitterQuery> a(u.size(), EmitterQuery(ref)), b(u.size(), EmitterQuery(ref));
    std::vector<EmitterSample> s(u.size());
    buggy_light.sample_n(u.size(), a.data(), u.data(), s.data());
    correct_light.sample_n(u.size(), b.data(), u.data(), s.data());
    size_t moved = 0;
    for (size_t i = 0; i < u.size(); ++i) moved += a[i].p != b[i].p;
    EXPECT_GT(moved, u.size() / 4);  // the uniform choice moves most points
}

}  // namespace
}  // namespace wb
