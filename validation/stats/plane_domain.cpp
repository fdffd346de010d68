#include "validation/stats/plane_domain.h"

#include "validation/stats/domain_kernels.h"
#include "validation/stats/plane_param.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wb::stats {
namespace {

class PlaneDomain final : public Domain {
public:
    PlaneDomain(const Vec3& eye, const Vec3& origin, const Vec3& e1, const Vec3& e2, double width, PlaneChart chart)
        : eye_(eye), origin_(origin), e1_(e1.normalized()), e2_(e2.normalized()), w_(width), chart_(chart) {
        n_ = e1_.cross(e2_).normalized();
        h_ = (eye_ - origin_).dot(n_);
        if (!(std::abs(h_) > 0) || !(w_ > 0)) throw std::invalid_argument("plane domain: the eye is on the plane");
        frame_ = {one_lane(eye_), one_lane(origin_), one_lane(e1_), one_lane(e2_), one_lane(n_), h_, w_,
                  chart_ == PlaneChart::Polar};
    }

    Chart chart(const Vec2& p) const override {
        double a, b, area_per_param;  // plane coordinates and dA / dp
        if (chart_ == PlaneChart::Cartesian) {
            a = w_ * std::tan(std::numbers::pi * (p.x() - 0.5));
            b = w_ * std::tan(std::numbers::pi * (p.y() - 0.5));
            // da/dx = pi w sec^2 = pi (w^2 + a^2) / w, likewise for b.
            area_per_param = std::numbers::pi * std::numbers::pi * (w_ * w_ + a * a) * (w_ * w_ + b * b) / (w_ * w_);
        } else {
            // rho^2 = w^2 y / (1 - y); dA = rho d rho d phi = (1/2) d(rho^2) d phi
            //       = (1/2) w^2 / (1 - y)^2 dy 2 pi dx.
            const double y = p.y(), rho = w_ * std::sqrt(y / (1 - y)), phi = 2 * std::numbers::pi * p.x();
            a = rho * std::cos(phi);
            b = rho * std::sin(phi);
            area_per_param = std::numbers::pi * w_ * w_ / ((1 - y) * (1 - y));
        }
        const Vec3 to_point = origin_ + a * e1_ + b * e2_ - eye_;
        const double r = to_point.norm();
        if (!std::isfinite(area_per_param) || !std::isfinite(r) || !(r > 0)) return {};
        return {to_point / r, std::abs(h_) / (r * r * r) * area_per_param, true};
    }

    std::optional<Vec2> to_param(const Vec3& d) const override { return param_or_nothing(plane_param(one_lane(d), frame_)); }
    void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const override {
        WB_SIMD_CALL(plane_cells, n, points, frame_, res_x, res_y, cells);
    }

    double measure() const override { return 2 * std::numbers::pi; }
    std::string name() const override { return chart_ == PlaneChart::Cartesian ? "plane of the light" : "plane of the light (polar)"; }

private:
    Vec3 eye_, origin_, e1_, e2_, n_;
    double h_ = 0, w_;
    PlaneChart chart_;
    PlaneFrame frame_;  // the same, for plane_param
};

}  // namespace

std::unique_ptr<Domain> make_plane_domain(const Vec3& eye, const Vec3& origin, const Vec3& e1, const Vec3& e2,
                                          double width, PlaneChart chart) {
    return std::make_unique<PlaneDomain>(eye, origin, e1, e2, width, chart);
}

}  // namespace wb::stats
