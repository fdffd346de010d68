# warpbench-gui lives here (GLFW + OpenGL 3.3 + Dear ImGui); see its issue.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
if(APP_SOURCES)
  find_package(glfw3 REQUIRED)
  find_package(OpenGL REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  add_executable(warpbench-gui ${APP_SOURCES})
  target_link_libraries(warpbench-gui PRIVATE warpbench_validation glfw OpenGL::GL PkgConfig::IMGUI)
endif()
