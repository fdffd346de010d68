find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per module; tests/ mirrors the source tree.
function(warpbench_test_module name dir lib)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${lib} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    WARPBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WARPBENCH_CLI="$<TARGET_FILE:warpbench>")
  add_dependencies(${name} warpbench)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
endfunction()

warpbench_test_module(test_renderer renderer warpbench_renderer)
warpbench_test_module(test_validation validation warpbench_validation)

# The whole validation suite at its quick level (warps, BSDFs, bug zoo).
add_test(NAME check_quick COMMAND warpbench check --quick --seed 1)
