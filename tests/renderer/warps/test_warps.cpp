#include "renderer/core/pcg32.h"
#include "renderer/warps/warps.h"

#include <gtest/gtest.h>

#include <functional>

using namespace wb;
using namespace wb::warp;

namespace {

// Midpoint rule over a box, in double: adequate for the smooth or piecewise
// constant densities here with a fine enough grid.
double integrate_2d(const std::function<double(double, double)>& f, double x0, double x1, double y0, double y1,
                    int n) {
    const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) sum += f(x0 + (i + 0.5) * hx, y0 + (j + 0.5) * hy);
    return sum * hx * hy;
}

// Integral of a density over the sphere in (phi, cos theta): equal-area, so
// dω = dphi dz.
double integrate_sphere(const std::function<double(const Vector3f&)>& pdf, int n = 600) {
    return integrate_2d(
        [&](double phi, double z) {
            const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
            const Vector3f v(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
            return pdf(v);
        },
        0.0, 2.0 * M_PI, -1.0, 1.0, n);
}

double integrate_plane(const std::function<double(const Point2f&)>& pdf, double lo, double hi, int n = 800) {
    return integrate_2d([&](double x, double y) { return pdf(Point2f(float(x), float(y))); }, lo, hi, lo, hi, n);
}

template <typename F>
void for_random_points(int count, F f) {
    PCG32 rng(7, 11);
    for (int i = 0; i < count; ++i) f(Point2f(rng.next_float(), rng.next_float()));
}

}  // namespace

TEST(Warps, PlanarPdfsIntegrateToOne) {
    EXPECT_NEAR(integrate_plane(square_to_uniform_square_pdf, -0.5, 1.5), 1.0, 5e-3);
    EXPECT_NEAR(integrate_plane(square_to_tent_pdf, -1.5, 1.5), 1.0, 5e-3);
    EXPECT_NEAR(integrate_plane(square_to_uniform_disk_pdf, -1.5, 1.5), 1.0, 5e-3);
    EXPECT_NEAR(integrate_plane(square_to_concentric_disk_pdf, -1.5, 1.5), 1.0, 5e-3);
    EXPECT_NEAR(integrate_plane(square_to_uniform_triangle_pdf, -0.5, 1.5), 1.0, 5e-3);
}

TEST(Warps, SphericalPdfsIntegrateToOne) {
    EXPECT_NEAR(integrate_sphere(square_to_uniform_sphere_pdf), 1.0, 1e-3);
    EXPECT_NEAR(integrate_sphere(square_to_uniform_hemisphere_pdf), 1.0, 5e-3);
    EXPECT_NEAR(integrate_sphere(square_to_cosine_hemisphere_pdf), 1.0, 5e-3);
    for (float cos_max : {-0.5f, 0.0f, 0.7f, 0.95f}) {
        const double integral = integrate_sphere(
            [cos_max](const Vector3f& v) { return square_to_uniform_spherical_cap_pdf(v, cos_max); }, 1000);
        EXPECT_NEAR(integral, 1.0, 5e-3) << "cos_theta_max " << cos_max;
    }
}

TEST(Warps, SamplesStayInsideTheSupport) {
    for_random_points(20000, [](const Point2f& u) {
        EXPECT_GT(square_to_tent_pdf(square_to_tent(u)), 0.0f);
        EXPECT_GT(square_to_uniform_disk_pdf(square_to_uniform_disk(u)), 0.0f);
        EXPECT_GT(square_to_concentric_disk_pdf(square_to_concentric_disk(u)), 0.0f);
        EXPECT_GT(square_to_uniform_triangle_pdf(square_to_uniform_triangle(u)), 0.0f);
        EXPECT_NEAR(square_to_uniform_sphere(u).norm(), 1.0f, 1e-5f);
        EXPECT_GE(square_to_uniform_hemisphere(u).z(), 0.0f);
        const Vector3f c = square_to_cosine_hemisphere(u);
        EXPECT_NEAR(c.norm(), 1.0f, 1e-5f);
        EXPECT_GE(c.z(), 0.0f);
        EXPECT_GT(square_to_uniform_spherical_cap_pdf(square_to_uniform_spherical_cap(u, 0.8f), 0.8f), 0.0f);
    });
}

TEST(Warps, PdfsAreZeroOutsideTheSupport) {
    EXPECT_EQ(square_to_uniform_square_pdf({1.5f, 0.5f}), 0.0f);
    EXPECT_EQ(square_to_tent_pdf({0.2f, -1.2f}), 0.0f);
    EXPECT_EQ(square_to_uniform_disk_pdf({0.8f, 0.8f}), 0.0f);
    EXPECT_EQ(square_to_uniform_triangle_pdf({0.6f, 0.6f}), 0.0f);
    EXPECT_EQ(square_to_uniform_hemisphere_pdf({0.0f, 0.6f, -0.8f}), 0.0f);
    EXPECT_EQ(square_to_cosine_hemisphere_pdf({0.0f, 0.6f, -0.8f}), 0.0f);
    EXPECT_EQ(square_to_uniform_spherical_cap_pdf({0.0f, 0.6f, 0.8f}, 0.9f), 0.0f);
}

TEST(Warps, InversesRoundTrip) {
    auto near = [](const Point2f& a, const Point2f& b) { return (a - b).cwiseAbs().maxCoeff() < 2e-4f; };
    for_random_points(20000, [&](const Point2f& u) {
        EXPECT_TRUE(near(tent_to_square(square_to_tent(u)), u));
        EXPECT_TRUE(near(uniform_disk_to_square(square_to_uniform_disk(u)), u));
        EXPECT_TRUE(near(concentric_disk_to_square(square_to_concentric_disk(u)), u)) << u.transpose();
        EXPECT_TRUE(near(uniform_sphere_to_square(square_to_uniform_sphere(u)), u));
        EXPECT_TRUE(near(uniform_hemisphere_to_square(square_to_uniform_hemisphere(u)), u));
        EXPECT_TRUE(near(cosine_hemisphere_to_square(square_to_cosine_hemisphere(u)), u));
        EXPECT_TRUE(near(uniform_spherical_cap_to_square(square_to_uniform_spherical_cap(u, 0.3f), 0.3f), u));
        EXPECT_TRUE(near(uniform_triangle_to_square(square_to_uniform_triangle(u)), u));
    });
}
