#include "renderer/render/filter.h"
#include "renderer/render/filter_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wb {
namespace {

std::unique_ptr<ReconstructionFilter> make_filter(const std::string& type, Properties props = {}) {
    SceneNode node;
    node.category = "rfilter";
    node.type = type;
    node.props = std::move(props);
    return create_filter(node);
}

// Midpoint rule over the support; the filters are piecewise smooth so 20000
// intervals give ~1e-7 relative accuracy.
double integrate(const ReconstructionFilter& f) {
    const int n = 20000;
    const double r = f.radius(), h = 2 * r / n;
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += f.eval(static_cast<float>(-r + (i + 0.5) * h));
    return sum * h;
}

// Sum of the weights a sample at offset x from one pixel centre gives to all
// pixel centres it reaches (x + k for integer k).
double weight_sum_over_pixels(const ReconstructionFilter& f, float x) {
    double sum = 0;
    for (int k = -20; k <= 20; ++k) sum += f.eval(x + static_cast<float>(k));
    return sum;
}

TEST(Filter, DefaultRadii) {
    EXPECT_FLOAT_EQ(make_filter("box")->radius(), 0.5f);
    EXPECT_FLOAT_EQ(make_filter("tent")->radius(), 1.0f);
    EXPECT_FLOAT_EQ(make_filter("gaussian")->radius(), 2.0f);
    EXPECT_FLOAT_EQ(make_filter("mitchell")->radius(), 2.0f);
    EXPECT_FLOAT_EQ(create_default_filter()->radius(), 2.0f);
    EXPECT_NE(create_default_filter()->to_string().find("Gaussian"), std::string::npos);
}

TEST(Filter, SymmetricAndZeroOutsideSupport) {
    for (const char* type : {"box", "tent", "gaussian", "mitchell"}) {
        const auto f = make_filter(type);
        for (float x = 0; x < 3; x += 0.0137f) EXPECT_EQ(f->eval(x), f->eval(-x)) << type << " at " << x;
        EXPECT_EQ(f->eval(f->radius() * 1.001f + 1e-4f), 0.0f) << type;
        EXPECT_GT(f->eval(0.0f), 0.0f) << type;
    }
}

// The table the image blocks splat with: within 1e-3 of the filter's peak
// on the support (h^2 max|f''| / 8, filter_table.h), exact at the
// centre and for box and tent, zero beyond the radius.
TEST(FilterTable, MatchesTheFilter) {
    for (const char* type : {"box", "tent", "gaussian", "mitchell"}) {
        const auto f = make_filter(type);
        const FilterTable table(*f);
        EXPECT_EQ(table.radius(), f->radius()) << type;
        EXPECT_EQ(table.eval(0.0f), f->eval(0.0f)) << type;
        const bool linear = std::string(type) == "box" || std::string(type) == "tent";
        for (float x = 0; x <= f->radius(); x += 0.00371f) {
            EXPECT_NEAR(table.eval(x), f->eval(x), linear ? 1e-6f : 1e-3f * f->eval(0.0f)) << type << " at " << x;
            EXPECT_EQ(table.eval(-x), table.eval(x)) << type << " at " << x;
        }
        if (std::string(type) != "box") EXPECT_EQ(table.eval(f->radius() * 1.5f), 0.0f) << type;
    }
}

// Box, tent and Mitchell-Netravali (any B, C) are partitions of unity: the
// weights a sample gives to the integer grid of pixel centres sum to one,
// and hence the profile integrates to one.
TEST(Filter, PartitionOfUnity) {
    for (const char* type : {"box", "tent", "mitchell"}) {
        const auto f = make_filter(type);
        EXPECT_NEAR(integrate(*f), 1.0, 1e-5) << type;
        for (float x = -0.49f; x < 0.5f; x += 0.07f) EXPECT_NEAR(weight_sum_over_pixels(*f, x), 1.0, 1e-5) << type;
    }
}

// Gaussian shifted to zero at r: integral sqrt(2 pi) s erf(r / (sqrt 2 s)) - 2 r exp(-r^2 / (2 s^2)).
TEST(Filter, GaussianIntegralMatchesClosedForm) {
    for (float stddev : {0.5f, 0.3f, 1.0f}) {
        Properties props;
        props.set("stddev", stddev);
        const auto f = make_filter("gaussian", props);
        const double s = stddev, r = f->radius();
        EXPECT_NEAR(r, 4 * s, 1e-6);
        const double expected = std::sqrt(2 * M_PI) * s * std::erf(r / (std::sqrt(2.0) * s)) - 2 * r * std::exp(-r * r / (2 * s * s));
        EXPECT_NEAR(integrate(*f), expected, 1e-5 * expected);
        EXPECT_NEAR(f->eval(static_cast<float>(r) * 0.9999f), 0.0f, 1e-4f);
    }
}

TEST(Filter, MitchellParametersAndRadius) {
    Properties props;
    props.set("B", 1.0f);
    props.set("C", 0.0f);
    props.set("radius", 1.0f);
    const auto f = make_filter("mitchell", props);
    EXPECT_FLOAT_EQ(f->radius(), 1.0f);
    // Cubic B-spline (B = 1, C = 0) at the centre: k(0) = (6 - 2B) / 6 = 2/3.
    EXPECT_NEAR(f->eval(0.0f), 2.0f / 3.0f, 1e-6f);
    EXPECT_NEAR(f->eval(0.5f), 1.0f / 6.0f, 1e-6f);  // k(1) = (-B-6C+6B+30C-12B-48C+8B+24C)/6 = B/6
}

TEST(Filter, MitchellAcceptsNoriLowerCaseParameters) {
    Properties props;
    props.set("b", 1.0f);
    props.set("c", 0.0f);
    EXPECT_NEAR(make_filter("mitchell", props)->eval(0.0f), 2.0f / 3.0f, 1e-6f);
}

TEST(Filter, RejectsUnknownTypeAndBadParameters) {
    EXPECT_THROW(make_filter("lanczos"), InputError);
    try {
        make_filter("lanczos");
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lanczos"), std::string::npos);
    }
    Properties negative;
    negative.set("radius", -1.0f);
    EXPECT_THROW(make_filter("tent", negative), InputError);
    Properties nan;
    nan.set("stddev", std::nanf(""));
    EXPECT_THROW(make_filter("gaussian", nan), InputError);
}

}  // namespace
}  // namespace wb
