// Truncated Gaussian filter, shifted down so that it reaches zero at the
// radius instead of jumping there (as in Nori and Mitsuba):
//   f(x) = max(0, exp(-x^2 / (2 sigma^2)) - exp(-r^2 / (2 sigma^2))).
#include "renderer/render/filters/filters.h"

#include <fmt/format.h>

namespace wb {
namespace {

class GaussianFilter final : public ReconstructionFilter {
public:
    GaussianFilter(float stddev, float radius)
        : stddev_(stddev), radius_(radius), value_at_radius_(gaussian(radius)) {}
    float radius() const override { return radius_; }
    float eval(float x) const override { return std::max(0.0f, gaussian(x) - value_at_radius_); }
    std::string to_string() const override {
        return fmt::format("GaussianFilter[stddev={}, radius={}]", stddev_, radius_);
    }

private:
    float gaussian(float x) const { return std::exp(-x * x / (2.0f * stddev_ * stddev_)); }

    float stddev_;
    float radius_;
    float value_at_radius_;
};

}  // namespace

// Defaults stddev 0.5 and radius 4 stddev (Mitsuba's rule; with the default
// stddev this is Nori's fixed radius 2).
std::unique_ptr<ReconstructionFilter> make_gaussian_filter(const Properties& props) {
    const float stddev = props.get_float_in("stddev", 0.5f, 1e-3f, 4.0f);
    return std::make_unique<GaussianFilter>(stddev, read_filter_radius(props, 4.0f * stddev));
}

}  // namespace wb
