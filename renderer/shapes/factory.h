// Shapes from scene nodes: obj, rectangle, cube, sphere.
#pragma once

#include "renderer/shapes/shape.h"

namespace wb {

std::unique_ptr<Shape> create_shape(const SceneNode& node);

// `filename` relative to the directory of the file the node was written in.
std::string resolve_relative_path(const SceneNode& node, const std::string& filename);

}  // namespace wb
