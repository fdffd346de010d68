#include "validation/checks/named_domain.h"

#include "renderer/core/log.h"
#include "renderer/warps/warps.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::checks;

namespace {

const stats::SampleBatchFunction cosine_sample = stats::batched([](IndependentSampler& s) {
    return stats::Sample{warp::square_to_cosine_hemisphere(s.next_2d()).cast<double>()};
});

}  // namespace

TEST(NamedDomain, NamesAndErrors) {
    for (const std::string& name : {"square", "symmetric_square", "disk", "sphere"}) {
        const NamedDomain d = make_named_domain(name, std::nullopt, cosine_sample, 0);
        EXPECT_EQ(d.rows, 20);
        EXPECT_EQ(d.domain->spherical(), name == "sphere") << name;
    }
    EXPECT_THROW(make_named_domain("spere", std::nullopt, cosine_sample, 0), InputError);
    EXPECT_THROW(make_named_domain("disk", stats::Vec3(0, 0, 1), cosine_sample, 0), InputError);
    EXPECT_THROW(make_named_domain("sphere", stats::Vec3(0, 0, 0), cosine_sample, 0), InputError);
    EXPECT_THROW(make_named_domain("sphere", std::nullopt, cosine_sample, 0, 0), InputError);
    EXPECT_EQ(make_named_domain("disk", std::nullopt, cosine_sample, 0, 12).rows, 12);
}

TEST(NamedDomain, CentredDomainsAreAsWideAsTheLobe) {
    const NamedDomain warped = make_named_domain("sphere", stats::Vec3(0, 0, 2), cosine_sample, 0);
    EXPECT_EQ(warped.domain->name(), "warped sphere");
    EXPECT_EQ(warped.rows, 40);
    const NamedDomain hemisphere = make_named_domain("hemisphere", std::nullopt, cosine_sample, 0);
    EXPECT_EQ(hemisphere.domain->name(), "upper hemisphere");
    EXPECT_FALSE(hemisphere.domain->to_param(stats::Vec3(0, 0, -1)).has_value());
}

