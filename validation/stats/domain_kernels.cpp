// The chi2 domains' binning on batches of doubles (see domain_kernels.h).
#include "renderer/core/simd_target.h"
#include "validation/stats/domain_kernels.h"
#include "validation/stats/disk_param.h"
#include "validation/stats/hemisphere_param.h"
#include "validation/stats/latlong_param.h"
#include "validation/stats/plane_param.h"
#include "validation/stats/sphere_param.h"
#include "validation/stats/warped_sphere_param.h"

namespace wb::simd::WB_SIMD_ISA {
namespace {

// The lanes of each coordinate of the points.
struct PointLanes {
    explicit PointLanes(const stats::PointColumns& points) : x(strided(points.x)), y(strided(points.y)), z(strided(points.z)) {}
    Vec3<Doubles> operator()(size_t first, size_t count) const { return {x(first, count), y(first, count), z(first, count)}; }
    StridedLanes<double> x, y, z;
};

// stats::cell_index of each valid lane, -1 for the others: the column and
// row floor(p * res) (p >= 0: the truncation), clamped to the last one for
// p = 1, in doubles (exact for any grid), converted in one pass.
void store_cells(const stats::ParamLanes<Doubles>& p, int res_x, int res_y, size_t first, size_t count, int* cells) {
    // An invalid lane's parameter may be NaN, which has no int (and SSE2's
    // floor goes through one): such lanes are rounded as 0, then dropped.
    const Doubles x = select(p.valid, p.p.x, Doubles(0.0)), y = select(p.valid, p.p.y, Doubles(0.0));
    const Doubles column = min(floor(x * Doubles(double(res_x))), Doubles(double(res_x - 1)));
    const Doubles row = min(floor(y * Doubles(double(res_y))), Doubles(double(res_y - 1)));
    alignas(64) double cell[Doubles::size];
    select(p.valid, row * Doubles(double(res_x)) + column, Doubles(-1.0)).store_aligned(cell);
    for (size_t k = 0; k < count; ++k) cells[first + k] = static_cast<int>(cell[k]);
}

// The cells of n points by `param` (a domain's *_param on a group of lanes).
template <class Param>
void cells_of(size_t n, const stats::PointColumns& points, int res_x, int res_y, int* cells, Param&& param) {
    const PointLanes lanes(points);
    for_each_group(n, Doubles::size, [&](size_t first, size_t count) {
        store_cells(param(lanes(first, count)), res_x, res_y, first, count, cells);
    });
}

// The charts of n parameters by `chart` (a domain's *_chart on a group of lanes).
template <class ChartFn>
void charts_of(size_t n, const Eigen::Vector2d* params, stats::Chart* out, ChartFn&& chart) {
    if (n == 0) return;
    const StridedLanes<double> x = strided(&params->x(), sizeof(Eigen::Vector2d)), y = strided(&params->y(), sizeof(Eigen::Vector2d));
    for_each_group(n, Doubles::size, [&](size_t first, size_t count) {
        const stats::ChartLanes<Doubles> c = chart(Vec2<Doubles>{x(first, count), y(first, count)});
        scatter(c.point.x, first, count, [&](size_t i, double v) { out[i].point.x() = v; });
        scatter(c.point.y, first, count, [&](size_t i, double v) { out[i].point.y() = v; });
        scatter(c.point.z, first, count, [&](size_t i, double v) { out[i].point.z() = v; });
        scatter(c.jacobian, first, count, [&](size_t i, double v) {
            out[i].jacobian = v;
            out[i].valid = true;
        });
    });
}

}  // namespace

void sphere_charts(size_t n, const Eigen::Vector2d* params, stats::Chart* out) {
    charts_of(n, params, out, [](const Vec2<Doubles>& p) { return stats::sphere_chart(p); });
}

void warped_sphere_charts(size_t n, const Eigen::Vector2d* params, const stats::WarpedSphereFrame& frame, stats::Chart* out) {
    charts_of(n, params, out, [&](const Vec2<Doubles>& p) { return stats::warped_sphere_chart(p, frame); });
}

void hemisphere_charts(size_t n, const Eigen::Vector2d* params, const stats::HemisphereChart<double>& chart, stats::Chart* out) {
    const stats::HemisphereChart<Doubles> lanes{Doubles(chart.a_re), Doubles(chart.a_im), Doubles(chart.k), Doubles(chart.sign)};
    charts_of(n, params, out, [&](const Vec2<Doubles>& p) { return stats::hemisphere_chart(p, lanes); });
}

void split_sphere_charts(size_t n, const Eigen::Vector2d* params, const stats::HemisphereChart<double>& upper,
                         const stats::HemisphereChart<double>& lower, stats::Chart* out) {
    charts_of(n, params, out, [&](const Vec2<Doubles>& p) { return stats::split_sphere_chart(p, upper, lower); });
}

void sphere_cells(size_t n, const stats::PointColumns& points, int res_x, int res_y, int* cells) {
    cells_of(n, points, res_x, res_y, cells, [](const Vec3<Doubles>& x) { return stats::sphere_param(x); });
}

void disk_cells(size_t n, const stats::PointColumns& points, int res_x, int res_y, int* cells) {
    cells_of(n, points, res_x, res_y, cells, [](const Vec3<Doubles>& x) { return stats::disk_param(x); });
}

void warped_sphere_cells(size_t n, const stats::PointColumns& points, const stats::WarpedSphereFrame& frame, int res_x,
                         int res_y, int* cells) {
    cells_of(n, points, res_x, res_y, cells,
             [&](const Vec3<Doubles>& x) { return stats::warped_sphere_param(x, frame); });
}

void hemisphere_cells(size_t n, const stats::PointColumns& points, const stats::HemisphereChart<double>& chart, int res_x,
                      int res_y, int* cells) {
    const stats::HemisphereChart<Doubles> lanes{Doubles(chart.a_re), Doubles(chart.a_im), Doubles(chart.k),
                                                Doubles(chart.sign)};
    cells_of(n, points, res_x, res_y, cells, [&](const Vec3<Doubles>& x) { return stats::hemisphere_param(x, lanes); });
}

void split_sphere_cells(size_t n, const stats::PointColumns& points, const stats::HemisphereChart<double>& upper,
                        const stats::HemisphereChart<double>& lower, int res_x, int res_y, int* cells) {
    cells_of(n, points, res_x, res_y, cells,
             [&](const Vec3<Doubles>& x) { return stats::split_sphere_param(x, upper, lower); });
}

void plane_cells(size_t n, const stats::PointColumns& points, const stats::PlaneFrame& frame, int res_x, int res_y,
                 int* cells) {
    cells_of(n, points, res_x, res_y, cells, [&](const Vec3<Doubles>& x) { return stats::plane_param(x, frame); });
}

void latlong_cells(size_t n, const stats::PointColumns& points, const stats::PiecewiseKnots& u_map,
                   const stats::PiecewiseKnots& v_map, int res_x, int res_y, int* cells) {
    cells_of(n, points, res_x, res_y, cells,
             [&](const Vec3<Doubles>& x) { return stats::latlong_param(x, u_map, v_map); });
}

}  // namespace wb::simd::WB_SIMD_ISA
