#include "validation/stats/domain.h"

#include "validation/stats/disk_param.h"
#include "validation/stats/domain_kernels.h"
#include "validation/stats/hemisphere_param.h"
#include "validation/stats/sphere_param.h"
#include "validation/stats/warped_sphere_param.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace wb::stats {
namespace {

constexpr double Pi = std::numbers::pi;

bool in_unit_interval(double v) { return v >= 0.0 && v <= 1.0; }

// The one-lane case of a *_chart formula.
Chart one_chart(const ChartLanes<double>& c) { return {Vec3(c.point.x, c.point.y, c.point.z), c.jacobian, true}; }

class AffineSquareDomain final : public Domain {
public:
    AffineSquareDomain(double lo, double hi, std::string name) : lo_(lo), hi_(hi), name_(std::move(name)) {}
    Chart chart(const Vec2& p) const override {
        const Vec2 x = Vec2::Constant(lo_) + (hi_ - lo_) * p;
        return {Vec3(x.x(), x.y(), 0.0), (hi_ - lo_) * (hi_ - lo_), true};
    }
    std::optional<Vec2> to_param(const Vec3& x) const override {
        const Vec2 p = (x.head<2>() - Vec2::Constant(lo_)) / (hi_ - lo_);
        if (x.z() != 0.0 || !in_unit_interval(p.x()) || !in_unit_interval(p.y())) return std::nullopt;
        return p;
    }
    double measure() const override { return (hi_ - lo_) * (hi_ - lo_); }
    bool spherical() const override { return false; }
    std::string name() const override { return name_; }

private:
    double lo_, hi_;
    std::string name_;
};

// p = (r^2, phi / 2 pi); dA = r dr dphi = (1/2) d(r^2) dphi = pi dp.
class DiskDomain final : public Domain {
public:
    Chart chart(const Vec2& p) const override {
        const double r = std::sqrt(p.x()), phi = 2 * Pi * p.y();
        return {Vec3(r * std::cos(phi), r * std::sin(phi), 0.0), Pi, true};
    }
    std::optional<Vec2> to_param(const Vec3& x) const override { return param_or_nothing(disk_param(one_lane(x))); }
    void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const override {
        WB_SIMD_CALL(disk_cells, n, points, res_x, res_y, cells);
    }
    double measure() const override { return Pi; }
    bool spherical() const override { return false; }
    std::string name() const override { return "disk"; }
};

// p = (phi / 2 pi, (cos theta + 1) / 2); d omega = d(cos theta) dphi = 4 pi dp.
class SphereDomain final : public Domain {
public:
    Chart chart(const Vec2& p) const override { return one_chart(sphere_chart(one_lane(p))); }
    void charts_n(size_t n, const Vec2* params, Chart* out) const override {
        WB_SIMD_CALL(sphere_charts, n, params, out);
    }
    std::optional<Vec2> to_param(const Vec3& x) const override { return param_or_nothing(sphere_param(one_lane(x))); }
    void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const override {
        WB_SIMD_CALL(sphere_cells, n, points, res_x, res_y, cells);
    }
    double measure() const override { return 4 * Pi; }
    std::string name() const override { return "sphere"; }
};

// Orthonormal basis around n (Duff et al. 2017, listing 3), in double.
void orthonormal_basis(const Vec3& n, Vec3& s, Vec3& t) {
    const double sign = std::copysign(1.0, n.z());
    const double a = -1.0 / (sign + n.z());
    const double b = n.x() * n.y() * a;
    s = Vec3(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
    t = Vec3(b, sign + n.y() * n.y() * a, -n.y());
}

// p = (phi' / 2 pi, g(u)) with u = 1 - cos theta' around the centre c.
// d omega = du dphi', so J = 2 pi du/dy. With g(u) = u / (u + k) * (2 + k) / 2
// and t = 2 y / (2 + k): u = k t / (1 - t), du/dy = 2 / (2 + k) * k / (1 - t)^2.
class WarpedSphereDomain final : public Domain {
public:
    WarpedSphereDomain(const Vec3& centre, double k) : c_(centre.normalized()), k_(k) {
        orthonormal_basis(c_, s_, t_);
        frame_ = {one_lane(c_), one_lane(s_), one_lane(t_), k_};
    }

    Chart chart(const Vec2& p) const override { return one_chart(warped_sphere_chart(one_lane(p), frame_)); }
    void charts_n(size_t n, const Vec2* params, Chart* out) const override {
        WB_SIMD_CALL(warped_sphere_charts, n, params, frame_, out);
    }
    std::optional<Vec2> to_param(const Vec3& x) const override {
        return param_or_nothing(warped_sphere_param(one_lane(x), frame_));
    }
    void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const override {
        WB_SIMD_CALL(warped_sphere_cells, n, points, frame_, res_x, res_y, cells);
    }
    double measure() const override { return 4 * Pi; }
    std::string name() const override { return "warped sphere"; }

private:
    Vec3 c_, s_, t_;
    double k_;
    WarpedSphereFrame frame_;  // the same, for warped_sphere_param
};

// Chart of a hemisphere: equal-area disk, Moebius recentring, warped polar
// binning (see domain.h). With w = rho e^{i phi'}, v = rho^2, y = g(v):
//   d omega = 2 dA_q            (equal-area map onto the unit disk, area pi vs 2 pi)
//   dA_q = |dq/dw|^2 dA_w,      dq/dw = (1 - |a|^2) / (1 + conj(a) w)^2
//   dA_w = (1/2) dv dphi' = pi (dv/dy) dx dy,
// and with t = y / (1 + k): v = k t / (1 - t), dv/dy = k / ((1 + k)(1 - t)^2).
class HemisphereDomain final : public Domain {
public:
    using Complex = std::complex<double>;

    HemisphereDomain(const Vec3& centre, double k, bool upper) : k_(k), sign_(upper ? 1.0 : -1.0) {
        const Vec3 c = centre.normalized();
        Complex a = disk_point(c.x(), c.y(), std::max(0.0, sign_ * c.z()));
        // A centre on the horizon would make the map singular; any a inside
        // the disk gives an exact chart, so pull it in slightly.
        if (std::abs(a) > MaxCentreRadius) a *= MaxCentreRadius / std::abs(a);
        a_ = a;
        param_chart_ = {a_.real(), a_.imag(), k_, sign_};
    }

    Chart chart(const Vec2& p) const override { return one_chart(hemisphere_chart(one_lane(p), param_chart_)); }
    void charts_n(size_t n, const Vec2* params, Chart* out) const override {
        WB_SIMD_CALL(hemisphere_charts, n, params, param_chart_, out);
    }
    std::optional<Vec2> to_param(const Vec3& x) const override {
        return param_or_nothing(hemisphere_param(one_lane(x), param_chart_));
    }
    void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const override {
        WB_SIMD_CALL(hemisphere_cells, n, points, param_chart_, res_x, res_y, cells);
    }
    double measure() const override { return 2 * Pi; }
    std::string name() const override { return sign_ > 0 ? "upper hemisphere" : "lower hemisphere"; }
    const HemisphereChart<double>& param_chart() const { return param_chart_; }

private:
    static constexpr double MaxCentreRadius = 0.999;
    // |q|^2 = 1 - z: the equal-area map, written without 0/0 at the pole.
    static Complex disk_point(double x, double y, double z) {
        const double scale = 1 / std::sqrt(1 + z);
        return {x * scale, y * scale};
    }
    double k_, sign_;
    Complex a_;
    HemisphereChart<double> param_chart_;  // the same, for hemisphere_param
};

const HemisphereDomain& hemisphere_half(const Domain& half) {
    const auto* h = dynamic_cast<const HemisphereDomain*>(&half);
    if (!h) throw std::invalid_argument("split sphere: each half must be a hemisphere domain, not a " + half.name());
    return *h;
}

class SplitSphereDomain final : public Domain {
public:
    SplitSphereDomain(std::unique_ptr<Domain> upper, std::unique_ptr<Domain> lower)
        : upper_(std::move(upper)),
          lower_(std::move(lower)),
          upper_chart_(hemisphere_half(*upper_).param_chart()),
          lower_chart_(hemisphere_half(*lower_).param_chart()) {}

    Chart chart(const Vec2& p) const override { return one_chart(split_sphere_chart(one_lane(p), upper_chart_, lower_chart_)); }
    void charts_n(size_t n, const Vec2* params, Chart* out) const override {
        WB_SIMD_CALL(split_sphere_charts, n, params, upper_chart_, lower_chart_, out);
    }
    std::optional<Vec2> to_param(const Vec3& x) const override {
        return param_or_nothing(split_sphere_param(one_lane(x), upper_chart_, lower_chart_));
    }
    void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const override {
        WB_SIMD_CALL(split_sphere_cells, n, points, upper_chart_, lower_chart_, res_x, res_y, cells);
    }
    double measure() const override { return upper_->measure() + lower_->measure(); }
    std::string name() const override { return "split sphere (" + upper_->name() + " | " + lower_->name() + ")"; }

private:
    std::unique_ptr<Domain> upper_, lower_;
    HemisphereChart<double> upper_chart_, lower_chart_;
};

}  // namespace

void Domain::charts_n(size_t n, const Vec2* params, Chart* out) const {
    for (size_t i = 0; i < n; ++i) out[i] = chart(params[i]);
}

void Domain::cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const {
    for (size_t i = 0; i < n; ++i) {
        const auto p = to_param(points[i]);
        cells[i] = p ? cell_index(*p, res_x, res_y) : -1;
    }
}

std::unique_ptr<Domain> make_square_domain() { return std::make_unique<AffineSquareDomain>(0.0, 1.0, "square"); }
std::unique_ptr<Domain> make_symmetric_square_domain() {
    return std::make_unique<AffineSquareDomain>(-1.0, 1.0, "square [-1,1]^2");
}
std::unique_ptr<Domain> make_disk_domain() { return std::make_unique<DiskDomain>(); }
std::unique_ptr<Domain> make_sphere_domain() { return std::make_unique<SphereDomain>(); }
std::unique_ptr<Domain> make_warped_sphere_domain(const Vec3& centre, double k) {
    return std::make_unique<WarpedSphereDomain>(centre, k);
}
std::unique_ptr<Domain> make_hemisphere_domain(const Vec3& centre, double k, bool upper) {
    return std::make_unique<HemisphereDomain>(centre, k, upper);
}
std::unique_ptr<Domain> make_split_sphere_domain(std::unique_ptr<Domain> upper, std::unique_ptr<Domain> lower) {
    return std::make_unique<SplitSphereDomain>(std::move(upper), std::move(lower));
}

}  // namespace wb::stats
