// ConvexMeshSight: what convexity proves about a sample's shadow ray, against
// the ray itself.
#include "renderer/core/sampler.h"
#include "renderer/core/simd_isa.h"
#include "renderer/emitters/area.h"
#include "renderer/shapes/accel.h"
#include "renderer/shapes/convex_mesh.h"
#include "renderer/shapes/primitives.h"

#include <gtest/gtest.h>

namespace wb {
namespace {

using Sight = ConvexMeshSight::Sight;

std::unique_ptr<TriangleMesh> mesh(MeshData data, const Transform& to_world, bool flip = false) {
    MeshOptions options;
    options.to_world = to_world;
    options.flip_normals = flip;
    return std::make_unique<TriangleMesh>(std::move(data), options, "test", SourceLocation{});
}

// A cube of side 1, tilted and off the origin (no face axis-aligned).
std::unique_ptr<TriangleMesh> tilted_cube() {
    return mesh(make_cube(), Transform::translate(Vector3f(0.1f, -0.2f, 0.3f)) * Transform::rotate(Vector3f(1, 2, 3), 37.0f) *
                                 Transform::scale(Vector3f::Constant(0.5f)));
}

// The emitter checks' pyramid: four faces over [-0.5, 0.5]^2, no base.
std::unique_ptr<TriangleMesh> pyramid() {
    MeshData m;
    m.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}, {0.25f, 0.15f, 0.2f}};
    m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    return mesh(std::move(m), Transform());
}

// What the emitter checks' shadow ray decides (hidden_by in
// validation/checks/emitter_checks.cpp: slack 1e-4, same facing 0.999).
bool ray_hidden(const Accel& accel, const EmitterQuery& q) {
    Intersection its;
    if (!accel.intersect(Ray3f(q.ref, q.wi, 0.0f, q.distance * 1.0001f), its)) return false;
    return its.t < q.distance * 0.9999f || EmitterQuery(q.ref, q.wi, its).n.dot(q.n) < 0.999f;
}

struct Tally {
    int first_surface = 0, behind = 0, unknown = 0, disagree = 0;
};

// n samples of the mesh's light from ref, each sight against its ray.
Tally tally(const TriangleMesh& shape, const ConvexMeshSight& convex, const Point3f& ref, int n) {
    const AreaEmitter emitter(shape, Color3f(1, 1, 1));
    const Accel accel({&shape});
    Sampler sampler(1, 5);
    sampler.start_stream(0);
    Tally t;
    for (int i = 0; i < n; ++i) {
        EmitterQuery q(ref);
        if (!(emitter.sample(q, sampler.next_2d()).pdf > 0)) continue;
        const bool hidden = ray_hidden(accel, q);
        switch (convex.sight(q.ref, q.p, q.n)) {
        case Sight::FirstSurface: ++t.first_surface; t.disagree += hidden; break;
        case Sight::BehindOtherFace: ++t.behind; t.disagree += !hidden; break;
        case Sight::Unknown: ++t.unknown; break;
        }
    }
    return t;
}

TEST(ConvexMesh, CubeIsClosedAndConvex) {
    const auto cube = tilted_cube();
    const auto convex = ConvexMeshSight::of(*cube);
    ASSERT_TRUE(convex);
    EXPECT_TRUE(convex->closed());
    EXPECT_NEAR(convex->largest_cosine_between_faces(), 0.0f, 1e-5f);
}

TEST(ConvexMesh, PyramidIsOpenAndConvex) {
    const auto convex = ConvexMeshSight::of(*pyramid());
    ASSERT_TRUE(convex);
    EXPECT_FALSE(convex->closed());
}

TEST(ConvexMesh, FlippedOrDentedMeshesAreNotConvex) {
    EXPECT_FALSE(ConvexMeshSight::of(*mesh(make_cube(), Transform(), true)));
    MeshData dented = make_cube();
    for (Point3f& p : dented.positions)
        if (p == Point3f(1, 1, 1)) p = Point3f(0.5f, 0.5f, 0.5f);  // one corner pushed in
    EXPECT_FALSE(ConvexMeshSight::of(*mesh(std::move(dented), Transform())));
}

// From outside, the faces toward ref are seen and the others hidden; from
// inside, everything is seen; the ray agrees on every sample.
// Near a crease (within the band rounding reaches) the ray decides: a few
// samples in 10^4 (the band grows with the distance).
void expect_few_unknown(const Tally& t, int n) {
    EXPECT_EQ(t.first_surface + t.behind + t.unknown, n);
    EXPECT_LT(t.unknown, n / 200);
}

TEST(ConvexMesh, CubeSightIsWhatTheShadowRayFinds) {
    const auto cube = tilted_cube();
    const auto convex = ConvexMeshSight::of(*cube);
    ASSERT_TRUE(convex);
    const Point3f centre(0.1f, -0.2f, 0.3f);
    for (const Vector3f& offset : {Vector3f(6, 12, 16), Vector3f(0.3f, 0.5f, 0.8f), Vector3f(1.5f, -2.0f, 1.2f),
                                   Vector3f(0.6f, 0.5f, 0.4f)}) {
        const Tally t = tally(*cube, *convex, centre + offset, 100000);
        EXPECT_EQ(t.disagree, 0) << offset.transpose();
        expect_few_unknown(t, 100000);
        EXPECT_GT(t.first_surface, 10000);
        EXPECT_GT(t.behind, 10000);
    }
    const Tally inside = tally(*cube, *convex, centre + Vector3f(0.1f, 0.2f, -0.15f), 100000);
    EXPECT_EQ(inside.disagree, 0);
    EXPECT_EQ(inside.behind, 0);
    expect_few_unknown(inside, 100000);
}

// The emitter checks' untilted cube from the bench's point (distance 3,
// theta 30 degrees): a sample exactly on a corner, where the ray found the
// face beside it (hidden, by the normal), is left to the ray, and so is
// every sample within the band of a crease.
TEST(ConvexMesh, CornersAndEdgesAreLeftToTheRay) {
    const auto cube = mesh(make_cube(), Transform::scale(Vector3f::Constant(0.5f)));
    const auto convex = ConvexMeshSight::of(*cube);
    ASSERT_TRUE(convex);
    const Point3f ref(1.5f, 0.0f, 2.598076f);
    EXPECT_EQ(convex->sight(ref, Point3f(0.5f, 0.5f, -0.5f), Normal3f(1, 0, 0)), Sight::Unknown);
    EXPECT_EQ(convex->sight(ref, Point3f(0.5f, 0.1f, 0.5f - 1e-6f), Normal3f(1, 0, 0)), Sight::Unknown);
    EXPECT_EQ(convex->sight(ref, Point3f(0.5f, 0.1f, 0.4f), Normal3f(1, 0, 0)), Sight::FirstSurface);
    EXPECT_EQ(convex->sight(ref, Point3f(-0.5f, 0.1f, 0.4f), Normal3f(-1, 0, 0)), Sight::BehindOtherFace);
    const Tally t = tally(*cube, *convex, ref, 1000000);
    EXPECT_EQ(t.disagree, 0);
    expect_few_unknown(t, 1000000);
}

// The pyramid has no base: from below, every face is seen through it (ref
// behind every plane); from beside, the faces turned away are left to the ray.
TEST(ConvexMesh, PyramidSightIsWhatTheShadowRayFinds) {
    const auto shape = pyramid();
    const auto convex = ConvexMeshSight::of(*shape);
    ASSERT_TRUE(convex);
    const Tally above = tally(*shape, *convex, Point3f(6, 10, 16), 100000);
    EXPECT_EQ(above.disagree, 0);
    EXPECT_EQ(above.behind, 0);
    expect_few_unknown(above, 100000);
    const Tally below = tally(*shape, *convex, Point3f(0.2f, -0.3f, -0.8f), 100000);
    EXPECT_EQ(below.disagree, 0);
    EXPECT_EQ(below.behind, 0);
    expect_few_unknown(below, 100000);
    const Tally beside = tally(*shape, *convex, Point3f(-1.9f, -0.7f, 0.05f), 100000);
    EXPECT_EQ(beside.disagree, 0);
    EXPECT_EQ(beside.behind, 0);
    EXPECT_GT(beside.unknown, 1000);
    EXPECT_GT(beside.first_surface, 10000);
}

// sights_n() in SIMD batches gives sight() lane for lane on every
// instruction set: the cube's and the pyramid's samples from outside, inside
// and beside, a corner and a point a hair from an edge (Unknown), in batches
// whose last group is short, read from an array of queries.
TEST(ConvexMesh, BatchedSightsAreTheOneAtATimeSightsOnEveryInstructionSet) {
    const auto cube = tilted_cube();
    const auto open = pyramid();
    const Point3f centre(0.1f, -0.2f, 0.3f);
    struct Case {
        const TriangleMesh* shape;
        Point3f ref;
    };
    const std::vector<Case> cases = {{cube.get(), centre + Vector3f(6, 12, 16)}, {cube.get(), centre + Vector3f(0.6f, 0.5f, 0.4f)},
                                     {cube.get(), centre + Vector3f(0.1f, 0.2f, -0.15f)}, {open.get(), Point3f(0.2f, -0.3f, -0.8f)},
                                     {open.get(), Point3f(-1.9f, -0.7f, 0.05f)}};
    for (const Case& c : cases) {
        const auto convex = ConvexMeshSight::of(*c.shape);
        ASSERT_TRUE(convex);
        const AreaEmitter emitter(*c.shape, Color3f(1, 1, 1));
        Sampler sampler(1, 9);
        sampler.start_stream(0);
        std::vector<EmitterQuery> q(1003, EmitterQuery(c.ref));
        for (EmitterQuery& e : q) emitter.sample(e, sampler.next_2d());
        q[7].p = c.shape->data().positions[0];  // a corner
        q[8].p = 0.5f * (c.shape->data().positions[0] + c.shape->data().positions[1]) + Vector3f::Constant(1e-7f);
        std::vector<Sight> expected;
        for (const EmitterQuery& e : q) expected.push_back(convex->sight(c.ref, e.p, e.n));
        EXPECT_EQ(expected[7], Sight::Unknown);
        for (const simd::Isa isa : simd::available_isas()) {
            const simd::ScopedIsa forced(isa);
            for (const size_t n : {size_t(0), size_t(1), size_t(17), q.size()}) {
                std::vector<Sight> batch(n, Sight::Unknown);
                convex->sights_n(n, c.ref, &q[0].p, &q[0].n, sizeof(EmitterQuery), batch.data());
                for (size_t i = 0; i < n; ++i)
                    ASSERT_EQ(batch[i], expected[i]) << simd::to_string(isa) << " sample " << i << " of " << n;
            }
        }
    }
}

}  // namespace
}  // namespace wb
