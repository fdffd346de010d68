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

# Builds of one tiny plugin for the loader's tests: two for reload, one
# against ABI version 1.
foreach(variant a b v1)
  add_library(reload_plugin_${variant} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/renderer/plugins/data/reload_plugin.c)
  target_link_libraries(reload_plugin_${variant} PRIVATE Warpbench::plugin m)
  set_target_properties(reload_plugin_${variant} PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
  add_dependencies(test_renderer reload_plugin_${variant})
endforeach()
target_compile_definitions(reload_plugin_b PRIVATE VARIANT_B)
target_compile_definitions(reload_plugin_v1 PRIVATE ABI_V1)
target_compile_definitions(test_renderer PRIVATE TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
warpbench_test_module(test_validation validation warpbench_validation)
# The command line's own pieces live in the warpbench executable; the ones
# tested alone are compiled into the test as well.
target_sources(test_validation PRIVATE ${PROJECT_SOURCE_DIR}/validation/cli/line_process.cpp
                                       ${PROJECT_SOURCE_DIR}/validation/cli/shell_command.cpp)

# GUI tests run warpbench-gui --screenshot under Xvfb (xvfb-run), never on a
# real display. One Xvfb at a time: xvfb-run -a races for display numbers.
if(TARGET warpbench-gui)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    file(GLOB_RECURSE app_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
    add_executable(test_app ${app_test_sources})
    target_link_libraries(test_app PRIVATE warpbench_renderer GTest::gtest GTest::gtest_main PkgConfig::STB fmt::fmt
                          nlohmann_json::nlohmann_json)
    target_compile_definitions(test_app PRIVATE
      WARPBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      WARPBENCH_CLI="$<TARGET_FILE:warpbench>"
      WARPBENCH_GUI="$<TARGET_FILE:warpbench-gui>"
      XVFB_RUN="${XVFB_RUN}")
    add_dependencies(test_app warpbench-gui warpbench)
    gtest_discover_tests(test_app DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app RESOURCE_LOCK xvfb TIMEOUT 120)
  else()
    message(STATUS "xvfb-run not found: the GUI tests are not built (scripts/setup installs xvfb)")
  endif()
endif()

# The real Nori as a test oracle (the nori_oracle fixture); before sdk/, whose
# Nori adapter tests build against the Nori tree it stages, and before
# external_tests.cmake, whose Nori test uses its variables.
include(${CMAKE_CURRENT_SOURCE_DIR}/nori_oracle.cmake)

# The plugin SDK: example plugins built out of tree, installed package, CLI on plugins.
add_subdirectory(sdk)

# The Python module's pytest files (they live beside the module, in python/tests).
if(TARGET _warpbench)
  add_subdirectory(${PROJECT_SOURCE_DIR}/python/tests ${CMAKE_CURRENT_BINARY_DIR}/python)
endif()

# The whole validation suite at its quick level (warps, BSDFs, bug zoo).
add_test(NAME check_quick COMMAND warpbench check --quick --seed 1)

# One phase function's chi2 from the command line: a correct sharp HG lobe
# is accepted, the zoo's unnormalised-cdf table rejected.
add_test(NAME chi2_phase_hg COMMAND warpbench chi2 --phase hg --param g=0.9 --theta 60 --samples 100000 --seed 1)
add_test(NAME chi2_phase_zoo_tabphase COMMAND warpbench chi2 --phase zoo/tabphase_unnormalised_cdf --samples 20000 --seed 1)
set_tests_properties(chi2_phase_zoo_tabphase PROPERTIES PASS_REGULAR_EXPRESSION "verdict +rejected")
# No AVX / SSE4 code outside the kernels of those instruction sets in the
# linked binaries (scripts/check-simd-isolation; docs/performance.md "No wide
# code outside the kernels"); skipped (77) without objdump. The release build
# only: it is the one shipped, and the sanitizer build (clang, instrumented)
# emits other inline copies, not checked.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
set(simd_isolation_binaries $<TARGET_FILE:warpbench>)
if(TARGET warpbench-gui)
  list(APPEND simd_isolation_binaries $<TARGET_FILE:warpbench-gui>)
endif()
add_test(NAME SimdIsolation COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-simd-isolation ${simd_isolation_binaries})
set_tests_properties(SimdIsolation PROPERTIES SKIP_RETURN_CODE 77)
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/validation/regress/suite_cases.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/validation/regress/external_tests.cmake)
