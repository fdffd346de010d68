#include "validation/stats/rotated_domain.h"

#include <vector>

namespace wb::stats {
namespace {

class RotatedDomain final : public Domain {
public:
    RotatedDomain(std::shared_ptr<const Domain> local, const Eigen::Matrix3d& rotation)
        : local_(std::move(local)), rotation_(rotation) {}

    Chart chart(const Vec2& p) const override {
        Chart c = local_->chart(p);
        c.point = rotation_ * c.point;
        return c;
    }
    std::optional<Vec2> to_param(const Vec3& x) const override { return local_->to_param(rotation_.transpose() * x); }
    // The local domain's batch (SIMD where it has one) on the points turned
    // back as to_param turns them.
    void cells_n(size_t n, const PointColumns& points, int res_x, int res_y, int* cells) const override {
        std::vector<double> x(n), y(n), z(n);
        for (size_t i = 0; i < n; ++i) {
            const Vec3 local = rotation_.transpose() * points[i];
            x[i] = local.x(), y[i] = local.y(), z[i] = local.z();
        }
        local_->cells_n(n, {x.data(), y.data(), z.data()}, res_x, res_y, cells);
    }
    double measure() const override { return local_->measure(); }
    bool spherical() const override { return local_->spherical(); }
    std::string name() const override { return local_->name() + " (rotated)"; }
    std::vector<double> jumps_x() const override { return local_->jumps_x(); }
    std::vector<double> jumps_y() const override { return local_->jumps_y(); }

private:
    std::shared_ptr<const Domain> local_;
    Eigen::Matrix3d rotation_;
};

}  // namespace

std::unique_ptr<Domain> make_rotated_domain(std::shared_ptr<const Domain> local, const Eigen::Matrix3d& rotation) {
    return std::make_unique<RotatedDomain>(std::move(local), rotation);
}

}  // namespace wb::stats
