// The parsed form of a scene file, identical for both dialects: a tree of
// objects, each with a category (what it is: "bsdf", "shape", ...), a plugin
// type in canonical names ("roughdielectric", "obj", ...), its properties and
// its children. Loaders (load_mitsuba.cpp, load_nori.cpp) produce it; the
// scene builder turns it into renderer objects. Nothing past this point knows
// which dialect a file was written in.
#pragma once

#include "renderer/scene/properties.h"

#include <memory>
#include <string>
#include <vector>

namespace wb {

struct SceneNode {
    std::string category;  // scene, integrator, sensor, film, rfilter, sampler, shape, bsdf, emitter, test
    std::string type;      // canonical plugin name
    std::string id;        // optional, for references
    std::string name;      // optional role inside the parent (Mitsuba's name="...")
    Properties props;
    std::vector<std::shared_ptr<SceneNode>> children;

    const SourceLocation& location() const { return props.location(); }
    // Children of one category, in file order.
    std::vector<std::shared_ptr<SceneNode>> children_of(const std::string& cat) const {
        std::vector<std::shared_ptr<SceneNode>> out;
        for (const auto& c : children)
            if (c->category == cat) out.push_back(c);
        return out;
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(location().file, location().line, what);
    }
};

}  // namespace wb
