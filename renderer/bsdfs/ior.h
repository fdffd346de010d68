// Indices of refraction: numeric values or the named media of Mitsuba's
// dielectric plugins (the same table of public physical constants).
#pragma once

#include "renderer/scene/properties.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wb {

// The named media, in the order Mitsuba's documentation lists them.
const std::vector<std::pair<std::string_view, float>>& named_iors();
std::optional<float> lookup_ior(std::string_view name);

// Reads an IOR property that is either a number or a medium name (a string
// that parses as a number is accepted too). Unknown names, NaN, Inf and
// values <= 0 are input errors located at the property.
float read_ior(const Properties& props, const std::string& name, float default_value);

}  // namespace wb
