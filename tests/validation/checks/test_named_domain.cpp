#include "validation/checks/named_domain.h"

#include "renderer/core/log.h"
#include "renderer/warps/warps.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::checks;

namespace {

stats::Sample cosine_sample(IndependentSampler& s) {
    return {warp::square_to_cosine_hemisphere(s.next_2d()).cast<double>()};
}

}  // namespace

TEST(NamedDomain, NamesAndErrors) {
    for (const std::string& name : {"square", "symmetric_square", "disk", "sphere"}) {
        const NamedDomain d = make_named_domain(name, std::nullopt, cosine_sample, 0);
        EXPECT_EQ(d.default_resolution, 20);
        EXPECT_EQ(d.domain->spherical(), name == "sphere") << name;
    }
    EXPECT_THROW(make_named_domain("spere", std::nullopt, cosine_sample, 0), InputError);
    EXPECT_THROW(make_named_domain("disk", stats::Vec3(0, 0, 1), cosine_sample, 0), InputError);
    EXPECT_THROW(make_named_domain("sphere", stats::Vec3(0, 0, 0), cosine_sample, 0), InputError);
}

TEST(NamedDomain, CentredDomainsAreAsWideAsTheLobe) {
    const NamedDomain warped = make_named_domain("sphere", stats::Vec3(0, 0, 2), cosine_sample, 0);
    EXPECT_EQ(warped.domain->name(), "warped sphere");
    EXPECT_EQ(warped.default_resolution, 40);
    const NamedDomain hemisphere = make_named_domain("hemisphere", std::nullopt, cosine_sample, 0);
    EXPECT_EQ(hemisphere.domain->name(), "upper hemisphere");
    EXPECT_FALSE(hemisphere.domain->to_param(stats::Vec3(0, 0, -1)).has_value());
}

TEST(NamedDomain, BufferedSamplerDrawsTheSameSequence) {
    stats::SampleBatchFunction batch = [](IndependentSampler& s, size_t n, stats::Sample* out) {
        for (size_t i = 0; i < n; ++i) out[i] = cosine_sample(s);
    };
    const stats::SampleFunction one = buffered(batch, 100);
    IndependentSampler a(1, 3), b(1, 3);
    a.start_stream(7);
    b.start_stream(7);
    std::vector<stats::Sample> direct(250);
    for (auto& s : direct) s = cosine_sample(b);
    for (int i = 0; i < 250; ++i) EXPECT_EQ(one(a).point, direct[i].point) << i;
}
