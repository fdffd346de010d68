# warpbench-gui: GLFW + OpenGL 3.3 core + Dear ImGui (Debian's libimgui, 1.86).
# A thin view over warpbench_validation; see docs/gui.md.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
if(APP_SOURCES)
  find_package(glfw3 REQUIRED)
  find_package(OpenGL REQUIRED)
  find_package(Threads REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

  # Shaders are embedded at build time so the binary runs from any directory.
  file(GLOB SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
  string(REPLACE ";" "|" SHADER_LIST "${SHADER_FILES}")
  set(EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
  add_custom_command(
    OUTPUT ${EMBEDDED_SHADERS}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${EMBEDDED_SHADERS} "-DSHADERS=${SHADER_LIST}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    DEPENDS ${SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    COMMENT "Embedding GLSL shaders" VERBATIM)

  add_executable(warpbench-gui ${APP_SOURCES} ${EMBEDDED_SHADERS})
  target_compile_definitions(warpbench-gui PRIVATE GL_GLEXT_PROTOTYPES)
  target_compile_options(warpbench-gui PRIVATE -Wall -Wextra)
  target_link_libraries(warpbench-gui PRIVATE warpbench_validation glfw OpenGL::GL PkgConfig::IMGUI
                        PkgConfig::STB CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
endif()
