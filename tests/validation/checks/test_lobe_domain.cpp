#include "validation/checks/lobe_domain.h"

#include "renderer/warps/warps.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace wb;
using namespace wb::checks;

namespace {

// 70 % uniform over the upper hemisphere, 30 % uniform in the cap
// 1 - cos theta <= 1e-4 around the pole: a wide lobe that draws most samples
// plus a sharp one (Nori's microfacet with alpha 0.001 in miniature). In the
// pole-centred chart |w|^2 = 1 - cos theta, so the cap's median width is 5e-5
// and the hemisphere's 0.5.
stats::SampleFunction wide_plus_sharp(bool tag_components) {
    return [tag_components](IndependentSampler& s) {
        const bool wide = s.next_1d() < 0.7f;
        const Point2f u = s.next_2d();
        const Vector3f d = warp::square_to_uniform_hemisphere(u);
        if (!wide) {
            const double one_minus_cos = 1e-4 * u.x(), phi = 2 * Pi * u.y();
            const double sin_theta = std::sqrt(one_minus_cos * (2 - one_minus_cos));
            return stats::Sample{stats::Vec3(sin_theta * std::cos(phi), sin_theta * std::sin(phi), 1 - one_minus_cos), 1,
                                 false, tag_components ? 2 : 0};
        }
        return stats::Sample{d.cast<double>(), 1, false, tag_components ? 1 : 0};
    };
}

}  // namespace

TEST(LobeDomain, PilotWidthIsThatOfTheNarrowestComponent) {
    const auto width = pilot_lobe_width(stats::batched(wide_plus_sharp(true)), stats::Vec3(0, 0, 1), true, 7);
    ASSERT_TRUE(width.has_value());
    EXPECT_GT(*width, 3e-5);
    EXPECT_LT(*width, 7e-5);
}

TEST(LobeDomain, UntaggedMixtureGetsTheWideMedian) {
    // The same samples without component tags: one median over the mixture
    // lands on the wide lobe, which is why the components are told apart.
    const auto width = pilot_lobe_width(stats::batched(wide_plus_sharp(false)), stats::Vec3(0, 0, 1), true, 7);
    ASSERT_TRUE(width.has_value());
    EXPECT_GT(*width, 0.1);
}

TEST(LobeDomain, NothingWhenNoSampleInTheHemisphere) {
    EXPECT_FALSE(pilot_lobe_width(stats::batched(wide_plus_sharp(true)), stats::Vec3(0, 0, -1), false, 7).has_value());
}
