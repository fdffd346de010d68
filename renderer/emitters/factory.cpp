#include "renderer/emitters/factory.h"

#include "renderer/emitters/area.h"
#include "renderer/emitters/constant.h"
#include "renderer/emitters/point.h"
#include "renderer/shapes/shape.h"

namespace wb {
namespace {

// Mitsuba's point light sits at `position`, or at the origin of `to_world`.
std::unique_ptr<Emitter> create_point(const SceneNode& node) {
    const Transform to_world = node.props.get_transform("to_world", Transform());
    const Point3f position = node.props.get_vector("position", Point3f(0, 0, 0));
    return std::make_unique<PointEmitter>(to_world.apply_point(position),
                                          node.props.get_color("intensity", Color3f::Ones()));
}

std::unique_ptr<Emitter> create_constant(const SceneNode& node, const BoundingBox3f& scene_bbox) {
    const float radius = scene_bbox.is_valid() ? 0.5f * scene_bbox.extents().norm() : 1.0f;
    return std::make_unique<ConstantEmitter>(node.props.get_color("radiance", Color3f::Ones()), radius);
}

std::unique_ptr<Emitter> create_top_level(const SceneNode& node, const BoundingBox3f& scene_bbox) {
    if (node.type == "point") return create_point(node);
    if (node.type == "constant") return create_constant(node, scene_bbox);
    node.fail(fmt::format("unknown emitter type '{}' here: expected point or constant", node.type));
}

}  // namespace

std::vector<std::unique_ptr<Emitter>> create_emitters(const std::vector<std::unique_ptr<Shape>>& shapes,
                                                      const std::vector<std::shared_ptr<const SceneNode>>& nodes,
                                                      const BoundingBox3f& scene_bbox) {
    std::vector<std::unique_ptr<Emitter>> emitters;
    for (const auto& shape : shapes) {
        if (!shape->area_emitter()) continue;
        emitters.push_back(std::make_unique<AreaEmitter>(*shape, shape->area_emitter()->radiance));
        shape->set_emitter(emitters.back().get());
    }
    for (const auto& node : nodes) {
        // Mitsuba's sampling_weight (default 1) is not implemented.
        if (node->props.has("sampling_weight") && node->props.get_float("sampling_weight") != 1.0f)
            node->props.fail("sampling_weight", fmt::format("sampling_weight = {} is not supported: emitters are "
                                                            "chosen by the integrator's light_choice",
                                                            node->props.get_float("sampling_weight")));
    }
    for (const auto& node : nodes)
        if (node->type != "area") emitters.push_back(create_top_level(*node, scene_bbox));
    for (std::size_t i = 0; i < emitters.size(); ++i) emitters[i]->set_index(static_cast<uint32_t>(i));
    return emitters;
}

}  // namespace wb
