// Fuzzes the OBJ reader and the triangle mesh built from what it reads
// (index checks, NaN vertices, degenerate triangles, area sampling tables).
#include "renderer/shapes/mesh.h"
#include "renderer/shapes/obj.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    wb::fuzz::silence_warnings();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return wb::fuzz::expect_clean([&] {
        const wb::SourceLocation where{"fuzz.xml", 1};
        wb::MeshData mesh = wb::parse_obj(wb::fuzz::as_text(data, size), "fuzz.obj", where);
        wb::TriangleMesh shape(std::move(mesh), {}, "fuzz", where);
        if (shape.area() > 0) shape.sample_position({0.5f, 0.5f});
    });
}
