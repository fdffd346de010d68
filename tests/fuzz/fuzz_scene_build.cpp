// Fuzzes the whole scene loader: parse, then Scene::build (shapes, meshes
// read from scenes/cbox/meshes, BSDFs, emitters, camera, film, integrator).
// Slower per input than fuzz_scene (it builds an Embree scene each time).
#include "renderer/scene/scene.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    wb::fuzz::silence_warnings();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return wb::fuzz::expect_clean([&] {
        const auto root = wb::parse_scene_string(wb::fuzz::as_text(data, size), wb::fuzz::VirtualScenePath);
        wb::Scene::build(*root);
    });
}
