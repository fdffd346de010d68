// The warps of warp_formulas.h on batches of floats (see warp_kernels.h).
#include "renderer/core/simd_target.h"
#include "renderer/warps/beckmann_visible_formulas.h"
#include "renderer/warps/microfacet_formulas.h"
#include "renderer/warps/piecewise_constant_formulas.h"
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

// The piecewise-constant formulas' table read, base[row * row_length + i]
// as floats, the index in integers: one hardware gather.
template <class T>
Floats table_entry(const T* base, const Floats& row, int row_length, const Floats& i) {
    using Ints = xsimd::batch<int32_t, Arch>;
    const Ints at = xsimd::batch_cast<int32_t>(row) * Ints(row_length) + xsimd::batch_cast<int32_t>(i);
    if constexpr (std::is_same_v<T, int>) return xsimd::batch_cast<float>(gather_at(base, at));
    else return gather_at(base, at);
}

void piecewise_constant_2d_n(size_t n, const warp::PiecewiseTables& tables, const Point2f* u, Point2f* out, float* pdf) {
    if (n == 0) return;
    const auto read = [](const auto* base, const Floats& row, int row_length, const Floats& i) {
        return table_entry(base, row, row_length, i);
    };
    const StridedLanes<float> u_x = strided(&u->x(), sizeof(Point2f)), u_y = strided(&u->y(), sizeof(Point2f));
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const auto s = warp::formula::piecewise_constant_sample(Vec2<Floats>{u_x(first, count), u_y(first, count)}, tables, read);
        scatter(s.p.x, first, count, [&](size_t i, float x) { out[i].x() = x; });
        scatter(s.p.y, first, count, [&](size_t i, float y) { out[i].y() = y; });
        store_lanes(pdf, s.pdf, first, count);
    });
}

void piecewise_constant_pdf_n(size_t n, const Point2f* p, const float* weights, int width, int height, float density_scale,
                              float* out) {
    if (n == 0) return;
    const StridedLanes<float> p_x = strided(&p->x(), sizeof(Point2f)), p_y = strided(&p->y(), sizeof(Point2f));
    const auto weight = [&](const Floats& column, const Floats& row) { return table_entry(weights, row, width, column); };
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Floats density = warp::formula::piecewise_constant_pdf(Vec2<Floats>{p_x(first, count), p_y(first, count)}, width,
                                                                     height, density_scale, weight);
        store_lanes(out, density, first, count);
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
