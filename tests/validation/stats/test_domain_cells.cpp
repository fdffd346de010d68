// Domain::cells_n (SIMD kernels of the *_param formulas, or to_param in a
// loop) locates points exactly as to_param does (their one-lane case), on
// every instruction set the CPU has: random points, the poles, the azimuth's seam, the grid's cell
// boundaries, the domain's boundary, and points that are not in it.
#include "renderer/core/simd_isa.h"
#include "validation/stats/domain.h"
#include "validation/stats/plane_domain.h"
#include "validation/stats/rotated_domain.h"
#include "tests/validation/stats/named_domains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace wb::stats {
namespace {

constexpr int ResX = 40, ResY = 20;

// 1003 points (a short last group at every width).
std::vector<Vec3> test_points(const Domain& domain) {
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    std::vector<Vec3> points = {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0),
                                Vec3(1, 0, -0.0), Vec3(0.6, 0.8, 0), Vec3(0.6, -0.8, -0.0), Vec3(2, 0, 0),
                                Vec3(1 + 0.99e-4, 0, 0), Vec3(1 + 1.01e-4, 0, 0), Vec3(0, 0, 0), Vec3(nan, 0, 1),
                                Vec3(0, nan, 0), Vec3(inf, 0, 0), Vec3(0, -inf, 1), Vec3(inf, 0, -1), Vec3(-inf, 1, 1),
                                Vec3(1, 1e-300, 0)};
    // The chart's own points: the seam (x = 0 and 1), the first and last
    // rows, and the grid's corners, where a last-bit difference would move a
    // point to the neighbouring cell; in double and rounded to float (as
    // the samplers produce them).
    for (int i = 0; i <= ResX; i += 4)
        for (int j = 0; j <= ResY; j += 2) {
            const Chart c = domain.chart(Vec2(double(i) / ResX, double(j) / ResY));
            if (!c.point.allFinite()) continue;
            points.push_back(c.point);
            points.push_back(c.point.cast<float>().cast<double>());
        }
    while (points.size() < 1003) {
        Vec3 d(g(rng), g(rng), g(rng));
        switch (points.size() % 4) {
            case 0: d.normalize(); break;
            case 1: d = d.normalized().cast<float>().cast<double>(); break;
            case 2: d = domain.spherical() ? Vec3(d.normalized()) : Vec3(d.x(), d.y(), 0) * u(rng); break;
            default: d = domain.chart(Vec2(u(rng), u(rng))).point; break;
        }
        points.push_back(d);
    }
    points.resize(1003);
    return points;
}

// Every domain (the SIMD kernels, and the default loop of the others), a
// lower hemisphere alone (sign -1 of the hemisphere kernel), and a rotated
// chart (the local batch on turned points).
std::vector<testing::NamedDomain> domains_to_bin() {
    std::vector<testing::NamedDomain> out = testing::all_domains();
    out.push_back({"lower hemisphere", [] { return make_hemisphere_domain(Vec3(-0.2, 0.1, -0.97).normalized(), 0.2, false); }});
    out.push_back({"rotated lat-long", [] {
                       const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
                       return make_rotated_domain(make_latlong_domain({0.25}, {0.5}), turn);
                   }});
    return out;
}

TEST(DomainCells, BatchEqualsToParamOnEveryInstructionSet) {
    for (const testing::NamedDomain& named : domains_to_bin()) {
        const auto domain = named.make();
        const std::vector<Vec3> points = test_points(*domain);
        std::vector<int> expected(points.size());
        size_t inside = 0;
        for (size_t i = 0; i < points.size(); ++i) {
            const auto p = domain->to_param(points[i]);
            expected[i] = p ? cell_index(*p, ResX, ResY) : -1;
            inside += p.has_value();
        }
        // Both kinds of point are there, so a kernel that marked all, or
        // none, outside would fail.
        EXPECT_GT(inside, points.size() / 4) << named.label;
        EXPECT_LT(inside, points.size()) << named.label;
        std::vector<double> x, y, z;
        for (const Vec3& p : points) x.push_back(p.x()), y.push_back(p.y()), z.push_back(p.z());
        for (const simd::Isa isa : simd::available_isas()) {
            const simd::ScopedIsa forced(isa);
            std::vector<int> cells(points.size(), -7);
            domain->cells_n(points.size(), {x.data(), y.data(), z.data()}, ResX, ResY, cells.data());
            for (size_t i = 0; i < points.size(); ++i)
                ASSERT_EQ(cells[i], expected[i]) << named.label << " on " << simd::to_string(isa) << ", point " << i
                                                 << " (" << points[i].transpose() << ")";
        }
    }
}

TEST(DomainCells, ScopedIsaPicksTheKernelsAndRestoresTheChoice) {
    const simd::Isa before = simd::active_isa();
    for (const simd::Isa isa : simd::available_isas()) {
        const simd::ScopedIsa forced(isa);
        EXPECT_EQ(simd::active_isa(), isa);
    }
    EXPECT_EQ(simd::active_isa(), before);
}

// eye + t d with d = (inf, 0, -1) meets the plane z = 0 at (inf, NaN):
// outside, not a NaN parameter (whose cell would be undefined behaviour).
TEST(DomainCells, PlaneMetAtNaNIsOutside) {
    const auto plane = make_plane_domain(Vec3(2, -1, 0.05), Vec3(0.1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 0.5,
                                         PlaneChart::Cartesian);
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(plane->to_param(Vec3(inf, 0, -1)));
    EXPECT_TRUE(plane->to_param(Vec3(0.3, 0.1, -1)));
}

TEST(DomainCells, SplitSphereNeedsHemisphereHalves) {
    EXPECT_THROW(make_split_sphere_domain(make_disk_domain(), make_hemisphere_domain(Vec3(0, 0, -1), 0.1, false)),
                 std::invalid_argument);
}

}  // namespace
}  // namespace wb::stats
