#include "renderer/render/filter.h"

#include "renderer/render/filters/filters.h"

#include <array>
#include <utility>

namespace wb {
namespace {

using FilterMaker = std::unique_ptr<ReconstructionFilter> (*)(const Properties&);

constexpr std::array<std::pair<const char*, FilterMaker>, 4> filter_types{{
    {"box", make_box_filter},
    {"tent", make_tent_filter},
    {"gaussian", make_gaussian_filter},
    {"mitchell", make_mitchell_filter},
}};

}  // namespace

std::unique_ptr<ReconstructionFilter> create_filter(const SceneNode& node) {
    for (const auto& [name, make] : filter_types)
        if (node.type == name) return make(node.props);
    node.fail(fmt::format("unknown reconstruction filter type '{}' (expected box, tent, gaussian or mitchell)",
                          node.type));
}

std::unique_ptr<ReconstructionFilter> create_default_filter() { return make_gaussian_filter(Properties{}); }

}  // namespace wb
