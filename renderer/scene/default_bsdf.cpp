#include "renderer/scene/default_bsdf.h"

#include <algorithm>

namespace wb {

void DefaultBSDFs::add_to(SceneNode& shape, float reflectance) {
    std::shared_ptr<SceneNode>& node = nodes_[reflectance];
    if (!node) {
        node = std::make_shared<SceneNode>();
        node->category = "bsdf";
        node->type = "diffuse";
        node->props.set_location(shape.location());
        node->props.set("reflectance", Color3f(Color3f::Constant(reflectance)), shape.location());
    }
    shape.children.push_back(node);
}

namespace {

bool has_child(const SceneNode& node, const char* category) {
    return std::any_of(node.children.begin(), node.children.end(),
                       [&](const auto& child) { return child->category == category; });
}

}  // namespace

bool has_bsdf_child(const SceneNode& shape) { return has_child(shape, "bsdf"); }
bool has_emitter_child(const SceneNode& shape) { return has_child(shape, "emitter"); }

}  // namespace wb
