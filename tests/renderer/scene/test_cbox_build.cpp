// The shipped Cornell box built in full: both files load with their BSDFs
// and light, without warnings. (tests/renderer/integrators/test_cbox_render.cpp
// renders them.)
#include "renderer/bsdfs/bsdf.h"
#include "renderer/scene/scene.h"
#include "renderer/shapes/shape.h"
#include "scene_test_util.h"

using namespace wb;
using namespace wb::test;

namespace {

std::unique_ptr<Scene> load_cbox(const std::string& file) {
    WarningCapture warnings;  // a shipped scene uses every property it sets
    auto scene = load_scene(source_path("scenes/cbox/" + file));
    EXPECT_TRUE(warnings.messages.empty()) << warnings.messages[0];
    return scene;
}

}  // namespace

TEST(CornellBoxLoad, BothFilesBuildWithTheirMaterialsAndLight) {
    for (const std::string file : {"cbox_mitsuba.xml", "cbox_nori.xml"}) {
        const auto scene = load_cbox(file);
        ASSERT_EQ(scene->shapes().size(), 8u) << file;
        EXPECT_EQ(scene->settings().spp, 16u);
        // Walls and light are diffuse; the spheres are a mirror and glass.
        for (int i = 0; i < 6; ++i) EXPECT_FALSE(scene->shapes()[i]->bsdf()->is_delta()) << file << " shape " << i;
        EXPECT_TRUE(scene->shapes()[6]->bsdf()->is_delta());
        EXPECT_FALSE(scene->shapes()[6]->bsdf()->has_transmission());
        EXPECT_TRUE(scene->shapes()[7]->bsdf()->is_delta());
        EXPECT_TRUE(scene->shapes()[7]->bsdf()->has_transmission());
        ASSERT_EQ(scene->emitter_nodes().size(), 1u);
        ASSERT_TRUE(scene->shapes()[5]->area_emitter().has_value());
        EXPECT_TRUE(scene->shapes()[5]->area_emitter()->radiance.isApprox(Color3f(17, 12, 4)));
    }
}
