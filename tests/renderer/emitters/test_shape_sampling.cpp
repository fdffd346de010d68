#include "renderer/core/sampler.h"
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

}  // namespace
}  // namespace wb
