// The shipped Cornell box through the whole pipeline: both files load (with
// their BSDFs and emitters) and render identical normals images.
#include "renderer/bsdfs/bsdf.h"
#include "renderer/render/render.h"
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

TEST(CornellBoxRender, BothFilesLoadWithTheirMaterialsAndLight) {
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

TEST(CornellBoxRender, BothDialectsRenderIdenticalNormalsImages) {
    RenderOptions options;
    options.spp = 4;
    options.threads = 2;
    options.with_variance = false;
    const RenderResult mitsuba = render(*load_cbox("cbox_mitsuba.xml"), options);
    const RenderResult nori = render(*load_cbox("cbox_nori.xml"), options);
    ASSERT_EQ(mitsuba.image.width(), 128);
    ASSERT_EQ(nori.image.width(), mitsuba.image.width());
    ASSERT_EQ(nori.image.height(), mitsuba.image.height());
    double sum = 0;
    for (int y = 0; y < mitsuba.image.height(); ++y)
        for (int x = 0; x < mitsuba.image.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                ASSERT_EQ(mitsuba.image.at(x, y, c), nori.image.at(x, y, c)) << x << ", " << y;
                sum += mitsuba.image.at(x, y, c);
            }
    EXPECT_GT(sum, 0.0);
}
