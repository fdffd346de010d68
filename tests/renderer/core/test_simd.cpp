// The SIMD kernels against the one-lane formulas they share (renderer/core/simd.h).
#include "renderer/core/simd.h"
#include "renderer/core/simd_isa.h"
#include "renderer/warps/warps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace wb {
namespace {

std::vector<Point2f> variates(size_t n) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<Point2f> out(n);
    for (Point2f& p : out) p = {u(rng), u(rng)};
    // The corners and the centre, where the formulas have their special cases.
    out[0] = {0.5f, 0.5f};
    out[1] = {0.0f, 0.0f};
    out[2] = {OneMinusEpsilon, 0.5f};
    return out;
}

// x and y, and z^2: near the horizon z = sqrt(1 - x^2 - y^2) turns a last-bit
// difference of x^2 + y^2 (6e-8) into 1e-4 of z (measured: 2.4e-4 at z = 4e-4).
float direction_difference(const Vector3f& a, const Vector3f& b) {
    return std::max({std::abs(a.x() - b.x()), std::abs(a.y() - b.y()), std::abs(a.z() * a.z() - b.z() * b.z())});
}

// n = 1003: whole vectors and a short last group at every width.
template <class Scalar, class Batch>
void expect_batch_matches_scalar(Scalar scalar, Batch batch, float tolerance = 4e-7f) {
    const std::vector<Point2f> u = variates(1003);
    std::vector<Vector3f> lanes(u.size(), Vector3f::Constant(-7.0f));
    batch(u.size(), u.data(), lanes.data());
    float worst = 0;
    for (size_t i = 0; i < u.size(); ++i) worst = std::max(worst, direction_difference(lanes[i], scalar(u[i])));
    // xsimd's sin/cos differ from glibc's in the last bits only.
    EXPECT_LE(worst, tolerance) << "on " << simd::to_string(simd::active_isa());
}

TEST(Simd, UniformSphereBatchIsTheScalarFormula) {
    expect_batch_matches_scalar(warp::square_to_uniform_sphere, warp::square_to_uniform_sphere_n);
}

TEST(Simd, CosineHemisphereBatchIsTheScalarFormula) {
    expect_batch_matches_scalar(warp::square_to_cosine_hemisphere, warp::square_to_cosine_hemisphere_n);
}

// Visible normals: GGX's closed form, and Beckmann's slope solved lane-wise
// in double with xsimd's exp and erfc (the converged root agrees to ~1e-8).
TEST(Simd, VisibleNormalBatchesAreTheScalarFormulas) {
    for (float theta : {0.0f, 40.0f, 75.0f, 89.5f})
        for (float alpha : {0.01f, 0.3f, 1.0f}) {
            const Vector3f wi = spherical_direction(deg_to_rad(theta), 0.7f);
            SCOPED_TRACE(testing::Message() << "theta " << theta << " alpha " << alpha);
            expect_batch_matches_scalar([&](const Point2f& u) { return warp::square_to_beckmann_visible(u, wi, alpha); },
                                        [&](size_t n, const Point2f* u, Vector3f* out) {
                                            warp::square_to_beckmann_visible_n(n, u, wi, alpha, out);
                                        },
                                        2e-6f);
            expect_batch_matches_scalar([&](const Point2f& u) { return warp::square_to_ggx_visible(u, wi, alpha); },
                                        [&](size_t n, const Point2f* u, Vector3f* out) {
                                            warp::square_to_ggx_visible_n(n, u, wi, alpha, out);
                                        },
                                        2e-6f);
        }
}

// The lane helpers a formula calls give, lane by lane, what the one-lane
// overloads give (std::nextafter, std::clamp with NaN passed through,
// safe_sqrt's NaN), at SSE2's width: every x86-64 CPU runs it, so the test
// runs everywhere. Argument-dependent lookup once sent clamp's min and max
// to xsimd's, whose max(NaN, 0) is 0: a NaN lane became cell 0 and its
// keep-in-cell walk never ended.
TEST(Simd, LaneHelpersAreTheOneLaneFunctions) {
    using Lanes = xsimd::batch<float, xsimd::sse2>;
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float tiny = std::numeric_limits<float>::denorm_min(), big = std::numeric_limits<float>::max();
    const std::vector<float> values = {0.0f, -0.0f, tiny, -tiny, 0.5f, -0.5f, 1.0f, -1.0f, 3e9f, big, -big, inf, -inf, nan};
    const auto bits = [](float f) {
        uint32_t b;
        std::memcpy(&b, &f, sizeof b);
        return b;
    };
    const auto same = [&](float a, float b) { return bits(a) == bits(b) || (a != a && b != b); };
    for (float x : values)
        for (float y : values) {
            const float lane = simd::nextafter(Lanes(x), Lanes(y)).get(0);
            EXPECT_TRUE(same(lane, simd::nextafter(x, y))) << "nextafter(" << x << ", " << y << "): " << lane;
        }
    for (float x : values) {
        const float clamped = simd::clamp(Lanes(x), Lanes(0.0f), Lanes(6.0f)).get(0);
        EXPECT_TRUE(same(clamped, simd::clamp(x, 0.0f, 6.0f))) << "clamp(" << x << "): " << clamped;
        const float root = simd::safe_sqrt(Lanes(x)).get(0);
        EXPECT_TRUE(same(root, simd::safe_sqrt(x))) << "safe_sqrt(" << x << "): " << root;
    }
}

TEST(Simd, ActiveIsaHasLanes) { EXPECT_GE(simd::float_lanes(simd::active_isa()), 4); }

}  // namespace
}  // namespace wb
