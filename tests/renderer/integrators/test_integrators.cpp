#include "renderer/integrators/integrator.h"

#include "renderer/render/render.h"
#include "renderer/scene/scene.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace wb {
namespace {

namespace fs = std::filesystem;

// A unit sphere at the origin seen from 5 units down -z, 33 x 33 pixels so
// that the centre pixel's centre ray hits the sphere's pole head-on.
std::unique_ptr<Scene> sphere_scene() {
    const fs::path path = fs::temp_directory_path() / fmt::format("wb_integrators_{}.xml", ::getpid());
    std::ofstream(path) << R"(<scene version="3.0.0">
    <integrator type="normals"/>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world"><lookat origin="0, 0, -5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="33"/><integer name="height" value="33"/>
            <rfilter type="box"/></film>
    </sensor>
    <shape type="sphere"><float name="radius" value="1"/></shape>
</scene>
)";
    auto scene = load_scene(path.string());
    fs::remove(path);
    return scene;
}

// The centre ray through pixel (16, 16) of a 33 x 33 image.
Ray3f centre_ray(const Scene& scene) { return scene.camera().generate_ray({16.5f, 16.5f}); }

TEST(Integrators, FactoryKnowsCanonicalNamesAndRejectsOthers) {
    for (const std::string& name : integrator_names()) EXPECT_EQ(create_integrator(name)->type(), name);
    EXPECT_EQ(create_integrator("normals")->type(), "normals");
    try {
        create_integrator("bidir");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'bidir'"), std::string::npos) << e.what();
    }
    SceneNode node;
    node.category = "integrator";
    node.type = "vpl";
    node.props.set_location({"scene.xml", 7});
    try {
        create_integrator(node);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "scene.xml");
        EXPECT_EQ(e.line(), 7);
        EXPECT_NE(std::string(e.what()).find("'vpl'"), std::string::npos);
    }
}

// Nori's convention: the colour is |n| of the shading normal.
TEST(Integrators, NormalsShowAbsoluteShadingNormal) {
    const auto scene = sphere_scene();
    const auto normals = create_integrator("normals");
    Sampler sampler;
    // The pole facing the camera has normal (0, 0, -1).
    const Color3f centre = normals->Li(*scene, sampler, centre_ray(*scene));
    EXPECT_NEAR(centre.x(), 0.0f, 1e-4f);
    EXPECT_NEAR(centre.y(), 0.0f, 1e-4f);
    EXPECT_NEAR(centre.z(), 1.0f, 1e-4f);
    // A grazing ray from the side sees the normal (-1, 0, 0) or so at y = 0.
    const Color3f side = normals->Li(*scene, sampler, Ray3f(Point3f(-5, 0, 0.01f), Vector3f(1, 0, 0)));
    EXPECT_NEAR(side.x(), 1.0f, 1e-3f);
    EXPECT_TRUE((side >= 0.0f).all());
    EXPECT_EQ(normals->Li(*scene, sampler, Ray3f(Point3f(0, 0, -5), Vector3f(0, 0, -1))).matrix(), Color3f::Zero().matrix());
}

TEST(Integrators, DepthIsRayDistanceToFirstHit) {
    const auto scene = sphere_scene();
    const auto depth = create_integrator("depth");
    Sampler sampler;
    const Color3f centre = depth->Li(*scene, sampler, centre_ray(*scene));
    EXPECT_NEAR(centre.x(), 4.0f, 1e-4f);
    EXPECT_EQ(centre.x(), centre.z());
    // From a point 2 units off the axis at x = 0.6, the hit is at z = -0.8.
    const Color3f off = depth->Li(*scene, sampler, Ray3f(Point3f(0.6f, 0, -3), Vector3f(0, 0, 1)));
    EXPECT_NEAR(off.x(), 2.2f, 1e-4f);
    EXPECT_EQ(depth->Li(*scene, sampler, Ray3f(Point3f(0, 3, -5), Vector3f(0, 0, 1))).x(), 0.0f);
}

TEST(Integrators, SceneRenderIsBitIdenticalWithOneAndTwoThreads) {
    auto scene = sphere_scene();
    scene->set_integrator(create_integrator("normals"));
    RenderOptions options;
    options.spp = 3;
    options.threads = 1;
    const Image one = render(*scene, options).image;
    options.threads = 2;
    const Image two = render(*scene, options).image;
    ASSERT_EQ(one.channel_count(), two.channel_count());
    EXPECT_EQ(std::memcmp(one.data(), two.data(), sizeof(float) * 33 * 33 * one.channel_count()), 0);
    EXPECT_NEAR(one.at(16, 16, 2), 1.0f, 0.01f);
    EXPECT_EQ(one.at(0, 0, 2), 0.0f);
}

}  // namespace
}  // namespace wb
