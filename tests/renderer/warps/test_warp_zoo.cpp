// The zoo warps are wrong in the way their catalogue says: their pdf does
// not describe their samples.
#include "renderer/core/pcg32.h"
#include "renderer/warps/warps.h"
#include "renderer/warps/zoo/warp_zoo.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::warp;

namespace {

// Fraction of `count` samples satisfying `inside`.
template <typename Sample, typename Inside>
double fraction(Sample sample, Inside inside, int count = 100000) {
    PCG32 rng(12, 34);
    int hits = 0;
    for (int i = 0; i < count; ++i) hits += inside(sample(Point2f(rng.next_float(), rng.next_float()))) ? 1 : 0;
    return double(hits) / count;
}

}  // namespace

TEST(WarpZoo, CatalogueNamesEveryVariant) {
    EXPECT_EQ(zoo::warp_zoo_catalog().size(), 4u);
    for (const auto& e : zoo::warp_zoo_catalog()) {
        EXPECT_FALSE(e.bug.empty());
        EXPECT_EQ(e.caught_by, "chi2");
    }
}

TEST(WarpZoo, CosineHemisphereClaimsTheUniformDensity) {
    // Samples follow cos/pi: P(z > 0.5) = 1 - 0.25 = 0.75; the claimed
    // uniform pdf would put 0.5 there.
    const double p = fraction(zoo::cosine_hemisphere_uniform_pdf, [](const Vector3f& v) { return v.z() > 0.5f; });
    EXPECT_NEAR(p, 0.75, 0.01);
    EXPECT_FLOAT_EQ(zoo::cosine_hemisphere_uniform_pdf_pdf(Vector3f(0, 0, 1)), Inv2Pi);
}

TEST(WarpZoo, BeckmannPdfWithoutCosineIsNotNormalised) {
    const Vector3f m = spherical_direction(0.6f, 0.3f);
    EXPECT_FLOAT_EQ(zoo::beckmann_pdf_missing_cos_pdf(m, 0.5f), square_to_beckmann_pdf(m, 0.5f) / m.z());
}

TEST(WarpZoo, LinearRadiusDiskCrowdsTheCentre) {
    const double p = fraction(zoo::uniform_disk_linear_radius, [](const Point2f& q) { return q.norm() < 0.5f; });
    EXPECT_NEAR(p, 0.5, 0.01);  // a uniform disk has 0.25 inside r = 0.5
    const double uniform = fraction(square_to_uniform_disk, [](const Point2f& q) { return q.norm() < 0.5f; });
    EXPECT_NEAR(uniform, 0.25, 0.01);
}

TEST(WarpZoo, CapPdfIntegratesToTheWrongTotal) {
    const float c = 0.5f;
    // Constant density over a cap of solid angle 2 pi (1 - c).
    const double total = zoo::spherical_cap_disk_normalisation_pdf(Vector3f(0, 0, 1), c) * 2 * M_PI * (1 - c);
    EXPECT_NEAR(total, 2.0 / (1.0 + c), 1e-5);
}
