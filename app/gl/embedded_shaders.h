// GLSL sources from shaders/, embedded at build time by app/embed_shaders.cmake.
#pragma once

#include <cstddef>
#include <string_view>

namespace wb::gui {

struct EmbeddedShader {
    const char* name;    // file name, e.g. "points.vert.glsl"
    const char* source;
};

extern const EmbeddedShader embedded_shaders[];
extern const std::size_t embedded_shader_count;

// Source of the embedded shader `name`; throws std::runtime_error if absent.
std::string_view embedded_shader(std::string_view name);

}  // namespace wb::gui
