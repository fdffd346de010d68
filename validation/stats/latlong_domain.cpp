#include "validation/stats/latlong_domain.h"

#include "validation/stats/domain_kernels.h"
#include "validation/stats/latlong_param.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wb::stats {
namespace {

constexpr double Pi = std::numbers::pi;

// An increasing piecewise-linear map of [0, 1] onto itself through the knots
// (p_k, x_k); its inverse is latlong_param.h's piecewise_inverse.
class PiecewiseLinear {
public:
    PiecewiseLinear(std::vector<double> p, std::vector<double> x) : p_(std::move(p)), x_(std::move(x)) {
        if (p_.size() < 2 || p_.size() > size_t(PiecewiseKnots::MaxKnots) || x_.size() != p_.size())
            throw std::logic_error("lat-long domain: a map has 2 to 4 knots");
        knots_.count = int(p_.size());
        std::copy(p_.begin(), p_.end(), knots_.p.begin());
        std::copy(x_.begin(), x_.end(), knots_.x.begin());
    }

    double forward(double p) const { return x_[piece(p_, p)] + slope(p) * (p - p_[piece(p_, p)]); }
    double slope(double p) const {
        const size_t k = piece(p_, p);
        return (x_[k + 1] - x_[k]) / (p_[k + 1] - p_[k]);
    }
    double inverse(double x) const { return piecewise_inverse(x, knots_); }
    std::vector<double> knots() const { return p_; }
    const PiecewiseKnots& lanes() const { return knots_; }

private:
    static size_t piece(const std::vector<double>& knots, double t) {
        const auto it = std::upper_bound(knots.begin() + 1, knots.end() - 1, t);
        return size_t(it - knots.begin()) - 1;
    }
    std::vector<double> p_, x_;
    PiecewiseKnots knots_;  // the same, for piecewise_inverse
};

// The knots that give [a, b] the middle `share` of the parameter, the rest
// shared in proportion to the lengths on either side.
PiecewiseLinear focused(std::optional<std::pair<double, double>> range, double share) {
    if (!range || range->first <= 0 || range->second >= 1) return {{0, 1}, {0, 1}};
    const auto [a, b] = *range;
    const double outside = (1 - share) / (1 - (b - a));
    const double pa = a * outside;
    return {{0, pa, pa + share, 1}, {0, a, b, 1}};
}

class LatLongDomain final : public Domain {
public:
    LatLongDomain(std::vector<double> u_edges, std::vector<double> v_edges, std::optional<LatLongFocus> f)
        : u_(focused(f ? std::optional(std::pair(f->u0, f->u1)) : std::nullopt, f ? f->share : 0)),
          v_(focused(f ? std::optional(std::pair(f->v0, f->v1)) : std::nullopt, f ? f->share : 0)),
          jumps_x_(jumps(u_, with_hemispheres(std::move(u_edges)))),
          jumps_y_(jumps(v_, v_edges)) {}

    Chart chart(const Vec2& p) const override {
        const double u = u_.forward(p.x()), v = v_.forward(p.y());
        const double theta = v * Pi, phi = u * 2 * Pi, sin_theta = std::sin(theta);
        const Vec3 d(std::sin(phi) * sin_theta, std::cos(theta), -std::cos(phi) * sin_theta);
        return {d, 2 * Pi * Pi * sin_theta * u_.slope(p.x()) * v_.slope(p.y()), true};
    }
    std::optional<Vec2> to_param(const Vec3& x) const override {
        return param_or_nothing(latlong_param(one_lane(x), u_.lanes(), v_.lanes()));
    }
    void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const override {
        WB_SIMD_CALL(latlong_cells, n, points, u_.lanes(), v_.lanes(), res_x, res_y, cells);
    }
    double measure() const override { return 4 * Pi; }
    std::string name() const override { return "lat-long sphere"; }
    std::vector<double> jumps_x() const override { return jumps_x_; }
    std::vector<double> jumps_y() const override { return jumps_y_; }

private:
    // The chi2 integrates the hemispheres z >= 0 and z < 0 as separate
    // pieces (a BSDF's density jumps at the horizon): z = -cos(phi) sin(theta)
    // is 0 along u = 1/4 and 3/4.
    static std::vector<double> with_hemispheres(std::vector<double> u_edges) {
        u_edges.push_back(0.25);
        u_edges.push_back(0.75);
        return u_edges;
    }
    // The texel edges in parameter space, and the focus's knots, where the
    // map's slope (a factor of J) jumps.
    static std::vector<double> jumps(const PiecewiseLinear& map, const std::vector<double>& edges) {
        std::vector<double> out = map.knots();
        for (double e : edges) out.push_back(map.inverse(e));
        std::sort(out.begin(), out.end());
        return out;
    }
    PiecewiseLinear u_, v_;
    std::vector<double> jumps_x_, jumps_y_;
};

}  // namespace

std::unique_ptr<Domain> make_latlong_domain(std::vector<double> u_edges, std::vector<double> v_edges,
                                            std::optional<LatLongFocus> focus) {
    return std::make_unique<LatLongDomain>(std::move(u_edges), std::move(v_edges), focus);
}

}  // namespace wb::stats
