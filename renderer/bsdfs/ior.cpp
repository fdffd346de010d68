#include "renderer/bsdfs/ior.h"

#include <charconv>
#include <cmath>

namespace wb {

const std::vector<std::pair<std::string_view, float>>& named_iors() {
    static const std::vector<std::pair<std::string_view, float>> table = {
        {"vacuum", 1.0f},
        {"helium", 1.00004f},
        {"hydrogen", 1.00013f},
        {"air", 1.000277f},
        {"carbon dioxide", 1.00045f},
        {"water", 1.3330f},
        {"acetone", 1.36f},
        {"ethanol", 1.361f},
        {"carbon tetrachloride", 1.461f},
        {"glycerol", 1.4729f},
        {"benzene", 1.501f},
        {"silicone oil", 1.52045f},
        {"bromine", 1.661f},
        {"water ice", 1.31f},
        {"fused quartz", 1.458f},
        {"pyrex", 1.470f},
        {"acrylic glass", 1.49f},
        {"polypropylene", 1.49f},
        {"bk7", 1.5046f},
        {"sodium chloride", 1.544f},
        {"amber", 1.55f},
        {"pet", 1.5750f},
        {"diamond", 2.419f},
    };
    return table;
}

std::optional<float> lookup_ior(std::string_view name) {
    for (const auto& [medium, ior] : named_iors())
        if (medium == name) return ior;
    return std::nullopt;
}

namespace {

std::optional<float> parse_number(const std::string& text) {
    float value = 0.0f;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return value;
}

std::string known_media_list() {
    std::string list;
    for (const auto& [medium, ior] : named_iors()) {
        if (!list.empty()) list += ", ";
        list += medium;
    }
    return list;
}

}  // namespace

float read_ior(const Properties& props, const std::string& name, float default_value) {
    float ior = default_value;
    if (props.has(name)) {
        // A number, or a string naming a medium (or spelling a number).
        bool is_string = true;
        std::string text;
        try {
            text = props.get_string(name);
        } catch (const InputError&) {
            is_string = false;
        }
        if (!is_string) {
            ior = props.get_float(name);
        } else if (auto named = lookup_ior(text)) {
            ior = *named;
        } else if (auto number = parse_number(text)) {
            ior = *number;
        } else {
            props.fail(name, fmt::format("unknown medium '{}' for '{}': expected a number or one of: {}", text, name,
                                         known_media_list()));
        }
    }
    if (!std::isfinite(ior) || ior <= 0.0f)
        props.fail(name, fmt::format("property '{}' = {}: an index of refraction must be finite and > 0", name, ior));
    return ior;
}

}  // namespace wb
