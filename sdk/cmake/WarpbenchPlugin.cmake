# warpbench_add_plugin(NAME [SOURCES] src... [ALLOW_UNDEFINED])
#
# Builds the MODULE library NAME (the file NAME.so: no "lib" prefix; a plugin
# is loaded with `--plugin NAME.so`, never linked against) from C and/or C++
# sources, the way Warpbench expects a plugin:
#   - links Warpbench::plugin (the header; nothing else),
#   - position-independent code,
#   - hidden visibility by default, and on ELF platforms a version script,
#     so that warpbench_plugin is the only symbol the library exports
#     (two plugins, or a plugin and Warpbench, never see each other's
#     functions, even when they use the same names),
#   - on Linux, undefined symbols are an error at link time (a misspelt
#     function fails the build, not the load), unless ALLOW_UNDEFINED
#     (needed e.g. with -fsanitize=address in the plugin's flags), and
#     libm is linked (sqrtf, cosf, ... of C sources).
# NAME is an ordinary target: add include directories, libraries or compile
# options with target_*() as usual.

# A global property, not a variable: the function may be called from any
# directory, whichever one found the package.
set_property(GLOBAL PROPERTY WARPBENCH_PLUGIN_MAP "${CMAKE_CURRENT_LIST_DIR}/warpbench_plugin.map")

function(warpbench_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "ALLOW_UNDEFINED" "" "SOURCES")
  set(sources ${arg_SOURCES} ${arg_UNPARSED_ARGUMENTS})
  if(NOT sources)
    message(FATAL_ERROR "warpbench_add_plugin(${name}): no sources")
  endif()
  get_property(map GLOBAL PROPERTY WARPBENCH_PLUGIN_MAP)
  add_library(${name} MODULE ${sources})
  target_link_libraries(${name} PRIVATE Warpbench::plugin)
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    POSITION_INDEPENDENT_CODE ON
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux" OR CMAKE_SYSTEM_NAME MATCHES "BSD")
    target_link_options(${name} PRIVATE "LINKER:--version-script=${map}")
    set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS "${map}")
    if(NOT arg_ALLOW_UNDEFINED)
      target_link_options(${name} PRIVATE "LINKER:--no-undefined")
    endif()
    # The C maths functions live in libm there (C++ gets it with libstdc++).
    target_link_libraries(${name} PRIVATE m)
  endif()
endfunction()
