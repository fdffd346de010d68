// Tent (triangle) filter: weight falls linearly from 1 at the pixel centre to
// 0 at the radius.
#include "renderer/render/filters/filters.h"

#include <fmt/format.h>

namespace wb {
namespace {

class TentFilter final : public ReconstructionFilter {
public:
    explicit TentFilter(float radius) : radius_(radius) {}
    float radius() const override { return radius_; }
    float eval(float x) const override { return std::max(0.0f, 1.0f - std::abs(x) / radius_); }
    std::string to_string() const override { return fmt::format("TentFilter[radius={}]", radius_); }

private:
    float radius_;
};

}  // namespace

std::unique_ptr<ReconstructionFilter> make_tent_filter(const Properties& props) {
    return std::make_unique<TentFilter>(read_filter_radius(props, 1.0f));
}

}  // namespace wb
