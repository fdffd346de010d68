// A parameter as a plugin declares it (sdk/include/warpbench/plugin.h): its
// kind, default and, for floats, the range the checks sweep. The catalogue
// keeps these for plugin entries, so that `check` can build a sweep and the
// GUI a slider for a type it has never seen.
#pragma once

#include "renderer/scene/properties.h"

#include <string>
#include <vector>

namespace wb {

struct DeclaredParam {
    enum class Kind { Float, Bool, Rgb, Choice };
    std::string name, description;
    Kind kind = Kind::Float;
    Properties::Value default_value;  // float, bool, Color3f or the choice's name
    float min = 0, max = 0;           // Float only
    bool logarithmic = false;         // Float only
    std::vector<std::string> choices;  // Choice only
};

}  // namespace wb
