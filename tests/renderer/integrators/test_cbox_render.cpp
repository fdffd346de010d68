// The shipped Cornell box rendered end to end (loader, camera, filter,
// film, integrator): the Mitsuba and Nori files give the same image, and
// the image is not mirrored.
#include "renderer/integrators/integrator.h"
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"

#include <gtest/gtest.h>

namespace wb {
namespace {

Image render_cbox(const std::string& file, const std::string& integrator, uint32_t spp) {
    auto scene = load_scene(std::string(WARPBENCH_SOURCE_DIR) + "/scenes/cbox/" + file);
    scene->set_integrator(create_integrator(integrator));
    RenderOptions options;
    options.spp = spp;
    options.seed = 3;
    options.with_variance = false;
    return render(*scene, options).image;
}

TEST(CornellBoxRender, DialectsGiveIdenticalNormalsImages) {
    const Image mitsuba = render_cbox("cbox_mitsuba.xml", "normals", 4);
    const Image nori = render_cbox("cbox_nori.xml", "normals", 4);
    ASSERT_EQ(mitsuba.width(), nori.width());
    ASSERT_EQ(mitsuba.height(), nori.height());
    float max_difference = 0, total = 0;
    for (int y = 0; y < mitsuba.height(); ++y)
        for (int x = 0; x < mitsuba.width(); ++x) {
            max_difference = std::max(max_difference, (mitsuba.color(x, y) - nori.color(x, y)).abs().maxCoeff());
            total += mitsuba.color(x, y).sum();
        }
    EXPECT_LE(max_difference, 1e-6f);
    EXPECT_GT(total, 0.5f * mitsuba.width() * mitsuba.height()) << "the box should fill the view";
}

// The mirror sphere stands at the back left (centre (-0.45, -0.649, -0.3)),
// the glass sphere at the front right (centre (0.45, -0.649, 0.3)); the
// camera is at (0, 0, 3.75). Along an image row through both, in front of
// the back wall, the nearest point on the right must be the front sphere.
TEST(CornellBoxRender, FrontSphereAppearsOnTheRight) {
    for (const char* file : {"cbox_mitsuba.xml", "cbox_nori.xml"}) {
        const Image depth = render_cbox(file, "depth", 1);
        const int row = depth.height() * 95 / 128;
        float nearest_left = Infinity, nearest_right = Infinity;
        // Columns where the back wall is behind the spheres (not the side walls).
        for (int x = depth.width() * 22 / 100; x < depth.width() * 78 / 100; ++x) {
            float& nearest = x < depth.width() / 2 ? nearest_left : nearest_right;
            nearest = std::min(nearest, depth.at(x, row, 0));
        }
        // Camera-to-centre distance minus the radius: 3.539 - 0.35 and 4.126 - 0.35;
        // the row misses the very nearest point by a little.
        EXPECT_NEAR(nearest_right, 3.19f, 0.05f) << file;
        EXPECT_NEAR(nearest_left, 3.78f, 0.05f) << file;
    }
}

}  // namespace
}  // namespace wb
