#include "renderer/bsdfs/factory.h"

#include "renderer/bsdfs/catalog.h"

namespace wb {

std::unique_ptr<BSDF> create_bsdf(const SceneNode& node) {
    const auto entry = find_bsdf_entry(node.type);
    if (!entry) node.fail(fmt::format("unknown bsdf type '{}': expected one of {}", node.type, known_bsdf_types()));
    std::unique_ptr<BSDF> bsdf = entry->create(node);
    node.props.warn_unqueried(fmt::format("bsdf '{}'", node.type));
    return bsdf;
}

}  // namespace wb
