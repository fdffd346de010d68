// Box filter: every sample within half a pixel counts equally.
#include "renderer/render/filters/filters.h"

#include <fmt/format.h>

namespace wb {
namespace {

class BoxFilter final : public ReconstructionFilter {
public:
    explicit BoxFilter(float radius) : radius_(radius) {}
    float radius() const override { return radius_; }
    float eval(float x) const override { return std::abs(x) <= radius_ ? 1.0f : 0.0f; }
    std::string to_string() const override { return fmt::format("BoxFilter[radius={}]", radius_); }

private:
    float radius_;
};

}  // namespace

std::unique_ptr<ReconstructionFilter> make_box_filter(const Properties& props) {
    return std::make_unique<BoxFilter>(read_filter_radius(props, 0.5f));
}

}  // namespace wb
