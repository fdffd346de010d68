// Creates a BSDF from its scene node (canonical Mitsuba property names).
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/scene/scene_node.h"

#include <memory>

namespace wb {

// Throws InputError for an unknown type (naming it and the known ones) or bad
// parameters; warns about properties the BSDF never read. Zoo variants
// (deliberately wrong, for the validation suite) are created as "zoo/<name>".
std::unique_ptr<BSDF> create_bsdf(const SceneNode& node);

}  // namespace wb
