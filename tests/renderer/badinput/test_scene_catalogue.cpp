// Bad-input catalogue for scenes, at library level: every case of
// scene_cases.h is an InputError naming the scene file, the line and what
// was expected. Some inputs are accepted on purpose, with a warning; they
// are checked here too.
#include "tests/renderer/badinput/scene_cases.h"
#include "tests/renderer/scene/scene_test_util.h"

#include "renderer/shapes/shape.h"

namespace wb {
namespace {

using catalogue::SceneCase;

class SceneCatalogue : public ::testing::TestWithParam<SceneCase> {};

TEST_P(SceneCatalogue, IsAnInputErrorWithFileAndLine) {
    const SceneCase& c = GetParam();
    for (const catalogue::MeshFile& mesh : c.meshes) test::write_file(mesh.name, mesh.text);
    test::expect_scene_error(c.name + ".xml", c.xml, c.message, c.line);
}

INSTANTIATE_TEST_SUITE_P(Cases, SceneCatalogue, ::testing::ValuesIn(catalogue::scene_cases()),
                         [](const auto& info) { return info.param.name; });

std::unique_ptr<Scene> load_with_mesh(const std::string& name, const std::string& obj, const std::string& inside = "") {
    test::write_file(name + ".obj", obj);
    return load_scene(test::write_file(name + ".xml", catalogue::mitsuba_scene(catalogue::mesh_shape(name + ".obj", inside))));
}

// Issue 3: alpha below 1e-4 is clamped with a warning naming file and line.
TEST(SceneCatalogueAccepted, TinyAlphaIsClampedWithAWarning) {
    test::WarningCapture warnings;
    const std::string path = test::write_file(
        "alpha_tiny.xml",
        catalogue::mitsuba_scene(catalogue::sphere_with("<bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"1e-7\"/></bsdf>")));
    EXPECT_NO_THROW(load_scene(path));
    EXPECT_TRUE(warnings.contains(path + ":9: alpha = 1e-07 is below 0.0001 and was clamped")) << ::testing::PrintToString(warnings.messages);
}

// A mesh without normals is shaded with its face normals, silently.
TEST(SceneCatalogueAccepted, MeshWithoutNormalsUsesFaceNormals) {
    test::WarningCapture warnings;
    const auto scene = load_with_mesh("no_normals", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
    ASSERT_EQ(scene->shapes().size(), 1u);
    EXPECT_TRUE(warnings.messages.empty()) << ::testing::PrintToString(warnings.messages);
}

// Zero normals in the file: face normals, with a warning naming the mesh.
TEST(SceneCatalogueAccepted, MeshWithZeroNormalsWarnsAndUsesFaceNormals) {
    test::WarningCapture warnings;
    load_with_mesh("zero_normals", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n");
    EXPECT_TRUE(warnings.contains("has zero or invalid vertex normals; using face normals"))
        << ::testing::PrintToString(warnings.messages);
}

// Degenerate triangles beside good ones carry no area, so they are never
// sampled; the mesh's area is that of the good ones.
TEST(SceneCatalogueAccepted, DegenerateTrianglesBesideGoodOnesAreHarmless) {
    const auto scene = load_with_mesh("some_degenerate", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 3 3 3\n",
                                      catalogue::area_light());
    ASSERT_EQ(scene->shapes().size(), 1u);
    EXPECT_NEAR(scene->shapes()[0]->area(), 0.5f, 1e-6f);
}

}  // namespace
}  // namespace wb
