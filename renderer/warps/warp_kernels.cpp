// The warps of warp_formulas.h on batches of floats (see warp_kernels.h).
#include "renderer/core/simd_target.h"
#include "renderer/warps/beckmann_visible_formulas.h"
#include "renderer/warps/microfacet_formulas.h"
#include "renderer/warps/warp_formulas.h"
#include "renderer/warps/warp_kernels.h"

namespace wb::simd::WB_SIMD_ISA {
namespace {

// out[i] = warp(u[i]) for a formula of a 2D variate.
template <class Warp>
void warp_n(size_t n, const Point2f* u, Vector3f* out, Warp&& warp) {
    if (n == 0) return;
    const StridedLanes<float> u_x = strided(&u->x(), sizeof(Point2f)), u_y = strided(&u->y(), sizeof(Point2f));
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> d = warp(Vec2<Floats>{u_x(first, count), u_y(first, count)});
        scatter(d.x, first, count, [&](size_t i, float x) { out[i].x() = x; });
        scatter(d.y, first, count, [&](size_t i, float y) { out[i].y() = y; });
        scatter(d.z, first, count, [&](size_t i, float z) { out[i].z() = z; });
    });
}

}  // namespace

void uniform_sphere_n(size_t n, const Point2f* u, Vector3f* out) {
    warp_n(n, u, out, [](const Vec2<Floats>& v) { return warp::formula::square_to_uniform_sphere(v); });
}

void cosine_hemisphere_n(size_t n, const Point2f* u, Vector3f* out) {
    warp_n(n, u, out, [](const Vec2<Floats>& v) { return warp::formula::square_to_cosine_hemisphere(v); });
}

void microfacet_sample_n(size_t n, const Point2f* u, float alpha, bool beckmann, Vector3f* out) {
    warp_n(n, u, out, [&](const Vec2<Floats>& v) { return formula::microfacet_sample(v, alpha, alpha, beckmann); });
}

void microfacet_visible_sample_n(size_t n, const Point2f* u, const Vector3f& wi, float alpha, bool beckmann, Vector3f* out) {
    const Vec3<Floats> w{Floats(wi.x()), Floats(wi.y()), Floats(wi.z())};
    formula::RecentSlopeNormaliser<Doubles> normaliser;
    warp_n(n, u, out, [&](const Vec2<Floats>& v) {
        return beckmann ? formula::beckmann_sample_visible(w, v, alpha, alpha, normaliser)
                        : formula::ggx_sample_visible(w, v, alpha, alpha);
    });
}

void piecewise_constant_2d_n(size_t n, const warp::PiecewiseLookup* in, float inv_width, float inv_height,
                             float density_scale, Point2f* out, float* pdf) {
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        auto lane = [&](auto field) { return gather<float>(first, count, [&](size_t i) { return field(in[i]); }); };
        const Floats v = warp::formula::piecewise_constant_point(
            lane([](const auto& l) { return l.u.y(); }), lane([](const auto& l) { return l.row_lo; }),
            lane([](const auto& l) { return l.row_hi; }), lane([](const auto& l) { return float(l.row); }), inv_height);
        const Floats x = warp::formula::piecewise_constant_point(
            lane([](const auto& l) { return l.u.x(); }), lane([](const auto& l) { return l.column_lo; }),
            lane([](const auto& l) { return l.column_hi; }), lane([](const auto& l) { return float(l.column); }), inv_width);
        const Floats p = warp::formula::piecewise_constant_density(lane([](const auto& l) { return l.weight; }), density_scale);
        scatter(x, first, count, [&](size_t i, float value) { out[i].x() = value; });
        scatter(v, first, count, [&](size_t i, float value) { out[i].y() = value; });
        scatter(p, first, count, [&](size_t i, float value) { pdf[i] = value; });
    });
}

void piecewise_constant_pdf_n(size_t n, const Point2f* p, const float* weights, int width, int height, float density_scale,
                              float* out) {
    using Ints = xsimd::batch<int32_t, Arch>;
    if (n == 0) return;
    const StridedLanes<float> p_x = strided(&p->x(), sizeof(Point2f)), p_y = strided(&p->y(), sizeof(Point2f));
    const auto weight = [&](const Floats& column, const Floats& row) {
        return gather_at(weights, Ints(xsimd::batch_cast<int32_t>(row) * Ints(width) + xsimd::batch_cast<int32_t>(column)));
    };
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Floats density = warp::formula::piecewise_constant_pdf(Vec2<Floats>{p_x(first, count), p_y(first, count)}, width,
                                                                     height, density_scale, weight);
        if (count == Floats::size)
            density.store_unaligned(out + first);
        else
            scatter(density, first, count, [&](size_t i, float d) { out[i] = d; });
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
