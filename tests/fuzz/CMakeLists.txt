# libFuzzer targets (clang -fsanitize=fuzzer); configured by the `fuzz`
# preset, run by scripts/fuzz. Each target is one fuzz_<name>.cpp.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE warpbench_validation)
  target_compile_definitions(${name} PRIVATE WARPBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# Writes the generated seed inputs (OpenEXR files, tiny meshes).
add_executable(make_fuzz_seeds make_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE OpenEXR::OpenEXR Imath::Imath)
