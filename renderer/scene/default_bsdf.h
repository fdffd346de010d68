// The BSDF of a shape that names none, which each dialect chooses its own way:
//   Mitsuba 3: diffuse 0.5, but diffuse 0 (black) when the shape emits
//              (mi.load_dict({'type': 'sphere', 'emitter': {...}}).bsdf() is
//              SmoothDiffuse[reflectance = 0]; tests/data/mitsuba-defaults.json);
//   Nori:      diffuse 0.5 for every mesh, emitters included (Mesh::activate).
// The loaders write that choice into the tree, so that the builder and
// everything after it never need to know the dialect.
#pragma once

#include "renderer/scene/scene_node.h"

namespace wb {

class DefaultBSDFs {
public:
    // Adds to `shape` (which has no bsdf child) a diffuse BSDF of the given
    // reflectance. Shapes given the same reflectance share one node, so the
    // builder makes one BSDF for all of them, as it does for a <ref>.
    void add_to(SceneNode& shape, float reflectance);

private:
    std::map<float, std::shared_ptr<SceneNode>> nodes_;
};

bool has_bsdf_child(const SceneNode& shape);
bool has_emitter_child(const SceneNode& shape);

}  // namespace wb
