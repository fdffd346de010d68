#include "renderer/core/pcg32.h"
#include "renderer/core/sampler.h"
#include "renderer/core/simd_isa.h"
#include "renderer/emitters/area.h"
#include "renderer/emitters/area_emission_formulas.h"
#include "renderer/emitters/area_emission_kernels.h"
#include "renderer/emitters/constant.h"
#include "renderer/emitters/light_chooser.h"
#include "renderer/emitters/point.h"
#include "renderer/shapes/sphere.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace wb {
namespace {

// Averaging 1 / pdf over the samples estimates the solid angle the sampled
// directions cover; for a sphere seen from outside that is the cone
// 2 pi (1 - cos theta_max), whatever the strategy.
double estimated_solid_angle(const Emitter& emitter, const Point3f& ref, int n, double& max_pdf_mismatch) {
    Sampler sampler(1, 3);
    sampler.start_stream(0);
    double sum = 0.0;
    max_pdf_mismatch = 0.0;
    for (int i = 0; i < n; ++i) {
        EmitterQuery q(ref);
        const EmitterSample s = emitter.sample(q, sampler.next_2d());
        EXPECT_GT(s.pdf, 0.0f);
        sum += 1.0 / s.pdf;
        max_pdf_mismatch = std::max(max_pdf_mismatch, std::abs(emitter.pdf(q) / s.pdf - 1.0));
    }
    return sum / n;
}

TEST(AreaEmitter, SphereConeCoversTheSubtendedSolidAngle) {
    for (const float distance : {1.5f, 10.0f, 300.0f}) {
        const Sphere sphere(Point3f(1, 2, 3), 0.5f, false);
        const AreaEmitter emitter(sphere, Color3f::Ones());
        const Point3f ref = sphere.center() + Vector3f(0, 0, distance);
        double mismatch = 0.0;
        const double omega = estimated_solid_angle(emitter, ref, 2000, mismatch);
        const double sin2 = sqr(0.5 / distance);
        const double expected = 2.0 * M_PI * sin2 / (1.0 + std::sqrt(1.0 - sin2));
        EXPECT_NEAR(omega / expected, 1.0, 1e-4) << "distance " << distance;
        EXPECT_LT(mismatch, 1e-4);
    }
}

TEST(AreaEmitter, SampledPointsLieOnTheVisibleSideOfTheSphere) {
    const Sphere sphere(Point3f(0, 0, 0), 1.0f, false);
    const AreaEmitter emitter(sphere, Color3f::Constant(2.0f));
    Sampler sampler(1, 5);
    sampler.start_stream(0);
    for (int i = 0; i < 500; ++i) {
        EmitterQuery q(Point3f(0, 0, 4));
        const EmitterSample s = emitter.sample(q, sampler.next_2d());
        EXPECT_NEAR(q.p.norm(), 1.0f, 1e-5f);
        EXPECT_NEAR((q.p - q.ref).norm(), q.distance, 1e-4f);
        EXPECT_LT(q.n.dot(q.wi), 0.0f);  // faces ref
        EXPECT_TRUE((s.weight == 2.0f / s.pdf).all());
    }
}

TEST(AreaEmitter, EmitsOnlyTowardItsNormal) {
    const Sphere sphere(Point3f(0, 0, 0), 1.0f, false);
    const AreaEmitter emitter(sphere, Color3f::Ones());
    EmitterQuery q(Point3f(0, 0, 3));
    q.wi = Vector3f(0, 0, -1);
    q.p = Point3f(0, 0, 1);
    q.n = Normal3f(0, 0, 1);
    EXPECT_TRUE((emitter.eval(q) == 1.0f).all());
    q.n = -q.n;
    EXPECT_TRUE((emitter.eval(q) == 0.0f).all());
}

TEST(AreaEmitter, InsideASphereSamplingIsByArea) {
    const Sphere sphere(Point3f(0, 0, 0), 1.0f, true);
    const AreaEmitter emitter(sphere, Color3f::Ones());
    double mismatch = 0.0;
    // Seen from inside, the sphere covers all 4 pi steradians.
    EXPECT_NEAR(estimated_solid_angle(emitter, Point3f(0.2f, 0.1f, 0), 20000, mismatch), 4.0 * M_PI, 0.1);
    EXPECT_LT(mismatch, 1e-3);
}

// An area light's samples in SIMD lanes (area_emission_kernels.cpp, every
// width the CPU has) are the one-lane formula's bit for bit, for densities
// that make no sample (0, negative, infinite, NaN) as for the others, and
// for points facing ref, facing away and edge-on (n . wi = +-0).
TEST(AreaEmitter, BatchedSampleWeightsAreTheOneLaneFormula) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<float> special = {0.0f, -0.0f, -1.0f, inf, -inf, nan, std::numeric_limits<float>::denorm_min(), 3e38f};
    PCG32 rng(5, 9);
    std::vector<EmitterQuery> q(1003);
    std::vector<float> pdf(q.size());
    for (size_t i = 0; i < q.size(); ++i) {
        q[i].wi = Vector3f(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f).normalized();
        q[i].n = Vector3f(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f).normalized();
        if (i % 7 == 0) q[i].n = Vector3f(-q[i].wi.y(), q[i].wi.x(), 0.0f);  // edge-on
        pdf[i] = i % 5 == 0 ? special[(i / 5) % special.size()] : 10.0f * rng.next_float();
    }
    const Color3f radiance(1.0f, 2.5f, 1e-3f);
    const auto same = [](float a, float b) { return a == b && std::signbit(a) == std::signbit(b); };
    for (const simd::Isa isa : simd::available_isas()) {
        const simd::ScopedIsa forced(isa);
        std::vector<EmitterSample> out(q.size());
        WB_SIMD_CALL(area_emission_samples_n, q.size(), q.data(), pdf.data(), radiance, out.data());
        for (size_t i = 0; i < q.size(); ++i) {
            const auto one = area_emission::sampled(simd::Vec3<float>{q[i].n.x(), q[i].n.y(), q[i].n.z()},
                                                    simd::Vec3<float>{q[i].wi.x(), q[i].wi.y(), q[i].wi.z()}, pdf[i],
                                                    simd::Vec3<float>{radiance.x(), radiance.y(), radiance.z()});
            ASSERT_TRUE(same(out[i].weight.x(), one.weight.x) && same(out[i].weight.y(), one.weight.y) &&
                        same(out[i].weight.z(), one.weight.z) && same(out[i].pdf, one.pdf))
                << simd::to_string(isa) << " query " << i << " pdf " << pdf[i];
            if (!(pdf[i] > 0.0f) || !(pdf[i] < inf)) ASSERT_EQ(one.pdf, 0.0f) << "pdf " << pdf[i] << " makes no sample";
        }
    }
}

TEST(PointEmitter, IrradianceFallsOffWithTheSquareOfTheDistance) {
    const PointEmitter emitter(Point3f(0, 2, 0), Color3f(1, 2, 3));
    EmitterQuery q(Point3f(0, 0, 0));
    const EmitterSample s = emitter.sample(q, Point2f(0.5f, 0.5f));
    EXPECT_TRUE(emitter.is_delta());
    EXPECT_FLOAT_EQ(q.distance, 2.0f);
    EXPECT_TRUE(q.wi.isApprox(Vector3f(0, 1, 0)));
    EXPECT_TRUE(s.weight.isApprox(Color3f(0.25f, 0.5f, 0.75f)));
}

TEST(ConstantEmitter, UniformOverTheSphere) {
    const ConstantEmitter emitter(Color3f::Constant(0.5f), 1.0f);
    EmitterQuery q(Point3f(0, 0, 0));
    const EmitterSample s = emitter.sample(q, Point2f(0.3f, 0.8f));
    EXPECT_FLOAT_EQ(s.pdf, Inv4Pi);
    EXPECT_NEAR(q.wi.norm(), 1.0f, 1e-6f);
    EXPECT_TRUE(std::isinf(q.distance));
    EXPECT_FLOAT_EQ(emitter.pdf(q), Inv4Pi);
    EXPECT_TRUE(s.weight.isApprox(Color3f::Constant(2.0f * Pi)));
}

std::vector<std::unique_ptr<Emitter>> two_point_lights() {
    std::vector<std::unique_ptr<Emitter>> emitters;
    emitters.push_back(std::make_unique<PointEmitter>(Point3f(0, 0, 0), Color3f::Constant(1.0f)));
    emitters.push_back(std::make_unique<PointEmitter>(Point3f(1, 0, 0), Color3f::Constant(3.0f)));
    for (uint32_t i = 0; i < emitters.size(); ++i) emitters[i]->set_index(i);
    return emitters;
}

TEST(LightChooser, UniformIgnoresPower) {
    const auto emitters = two_point_lights();
    const LightChooser chooser(emitters, LightChoice::Uniform);
    EXPECT_FLOAT_EQ(chooser.probability(*emitters[0]), 0.5f);
    EXPECT_EQ(chooser.choose(0.49f).emitter, emitters[0].get());
    EXPECT_EQ(chooser.choose(0.51f).emitter, emitters[1].get());
}

TEST(LightChooser, ByPowerIsProportionalToPower) {
    const auto emitters = two_point_lights();
    const LightChooser chooser(emitters, LightChoice::Power);
    EXPECT_FLOAT_EQ(chooser.probability(*emitters[0]), 0.25f);
    EXPECT_FLOAT_EQ(chooser.probability(*emitters[1]), 0.75f);
    EXPECT_EQ(chooser.choose(0.24f).emitter, emitters[0].get());
    const auto choice = chooser.choose(0.26f);
    EXPECT_EQ(choice.emitter, emitters[1].get());
    EXPECT_FLOAT_EQ(choice.probability, 0.75f);
}

TEST(LightChooser, RejectsUnknownRules) { EXPECT_THROW(parse_light_choice("random"), InputError); }

}  // namespace
}  // namespace wb
