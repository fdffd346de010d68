#include "renderer/core/sampler.h"
#include "renderer/core/simd_isa.h"
#include "renderer/emitters/area.h"
#include "renderer/emitters/shape_sampling.h"
#include "renderer/shapes/accel.h"
#include "renderer/shapes/sphere.h"

#include <gtest/gtest.h>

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

// The batched sample (the cone in SIMD at every width the CPU has) is the
// one-query sample lane for lane, to the last bits that xsimd's sin/cos
// change: the same density, directions and points within 1e-6, the same
// weight wherever the sample is not edge-on (its sign test there rounds).
TEST(ShapeSampling, BatchedSphereSamplesAreTheOneAtATimeSamples) {
    const Sphere sphere(Point3f(0.1f, -0.2f, 0.3f), 0.5f, false);
    const AreaEmitter emitter(sphere, Color3f(1, 2, 4));
    constexpr size_t N = 1003;  // a short last group at every width
    std::vector<Point2f> u(N);
    Sampler sampler(1, 9);
    sampler.start_stream(0);
    for (Point2f& v : u) v = sampler.next_2d();
    for (const Point3f& ref : {Point3f(6, 7, 8), Point3f(0.4f, 0.2f, 0.8f)}) {
        for (const simd::Isa isa : simd::available_isas()) {
            const simd::ScopedIsa forced(isa);
            std::vector<EmitterQuery> q(N, EmitterQuery(ref));
            std::vector<EmitterSample> s(N);
            emitter.sample_n(N, q.data(), u.data(), s.data());
            for (size_t i = 0; i < N; ++i) {
                EmitterQuery one(ref);
                const EmitterSample expected = emitter.sample(one, u[i]);
                ASSERT_EQ(s[i].pdf, expected.pdf) << simd::to_string(isa) << " sample " << i;
                EXPECT_LT((q[i].wi - one.wi).norm(), 1e-6f) << simd::to_string(isa) << " sample " << i;
                EXPECT_LT((q[i].p - one.p).norm(), 1e-6f) << simd::to_string(isa) << " sample " << i;
                EXPECT_LT((q[i].n - one.n).norm(), 2e-6f) << simd::to_string(isa) << " sample " << i;
                EXPECT_NEAR(q[i].distance, one.distance, 1e-6f * one.distance);
                if (std::abs(one.n.dot(one.wi)) > 1e-3f) EXPECT_TRUE((s[i].weight == expected.weight).all()) << "sample " << i;
            }
        }
    }
}

}  // namespace
}  // namespace wb
