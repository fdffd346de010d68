// The shipped Cornell box: its Mitsuba and Nori files describe the same
// geometry and camera, so they give identical normals images.
#include "renderer/render/camera.h"
#include "renderer/scene/scene.h"
#include "renderer/shapes/accel.h"
#include "renderer/shapes/factory.h"
#include "renderer/shapes/shape.h"
#include "scene_test_util.h"

using namespace wb;
using namespace wb::test;

namespace {

struct Geometry {
    std::shared_ptr<SceneNode> root;
    std::vector<std::unique_ptr<Shape>> shapes;
    std::unique_ptr<Accel> accel;
    std::unique_ptr<Camera> camera;
};

Geometry load_geometry(const std::string& file) {
    Geometry g;
    g.root = parse_scene_file(source_path("scenes/cbox/" + file));
    std::vector<const Shape*> pointers;
    for (const auto& node : g.root->children_of("shape")) {
        g.shapes.push_back(create_shape(*node));
        pointers.push_back(g.shapes.back().get());
    }
    g.accel = std::make_unique<Accel>(pointers);
    g.camera = create_camera(*g.root->children_of("sensor").at(0));
    return g;
}

// The shading normal of the first hit through each pixel centre, (9, 9, 9) on a miss.
std::vector<Vector3f> normals_image(const Geometry& g) {
    std::vector<Vector3f> image;
    const Vector2i res = g.camera->resolution();
    for (int y = 0; y < res.y(); ++y)
        for (int x = 0; x < res.x(); ++x) {
            Intersection its;
            const bool hit = g.accel->intersect(g.camera->generate_ray(Point2f(x + 0.5f, y + 0.5f)), its);
            image.push_back(hit ? Vector3f(its.shading.n) : Vector3f::Constant(9));
        }
    return image;
}

}  // namespace

TEST(CornellBox, BothDialectsDescribeTheSameScene) {
    const auto mitsuba = parse_scene_file(source_path("scenes/cbox/cbox_mitsuba.xml"));
    const auto nori = parse_scene_file(source_path("scenes/cbox/cbox_nori.xml"));
    const auto m_shapes = mitsuba->children_of("shape"), n_shapes = nori->children_of("shape");
    ASSERT_EQ(m_shapes.size(), 8u);
    ASSERT_EQ(n_shapes.size(), m_shapes.size());
    for (std::size_t i = 0; i < m_shapes.size(); ++i) {
        const SceneNode& m = *m_shapes[i];
        const SceneNode& n = *n_shapes[i];
        EXPECT_EQ(m.type, n.type) << "shape " << i;
        const Transform mt = m.props.get_transform("to_world", Transform()), nt = n.props.get_transform("to_world", Transform());
        EXPECT_LT((mt.matrix() - nt.matrix()).cwiseAbs().maxCoeff(), 1e-6f) << "shape " << i;
        if (m.type == "obj") EXPECT_EQ(m.props.get_string("filename"), n.props.get_string("filename"));
        if (m.type == "sphere") {
            EXPECT_LT((m.props.get_vector("center") - n.props.get_vector("center")).norm(), 1e-6f);
            EXPECT_FLOAT_EQ(m.props.get_float("radius"), n.props.get_float("radius"));
        }
        EXPECT_EQ(m.children_of("emitter").size(), n.children_of("emitter").size()) << "shape " << i;
    }
    const auto m_sensor = mitsuba->children_of("sensor").at(0), n_sensor = nori->children_of("sensor").at(0);
    EXPECT_LT((m_sensor->props.get_transform("to_world").matrix() - n_sensor->props.get_transform("to_world").matrix())
                  .cwiseAbs().maxCoeff(), 1e-6f);
    EXPECT_FLOAT_EQ(m_sensor->props.get_float("fov"), n_sensor->props.get_float("fov"));
    // spp 16 by default in both; -D spp=N overrides the Mitsuba one.
    EXPECT_EQ(m_sensor->children_of("sampler").at(0)->props.get_int("sample_count"), 16);
    EXPECT_EQ(n_sensor->children_of("sampler").at(0)->props.get_int("sample_count"), 16);
    const auto overridden = parse_scene_file(source_path("scenes/cbox/cbox_mitsuba.xml"), {{"spp", "4"}});
    EXPECT_EQ(overridden->children_of("sensor").at(0)->children_of("sampler").at(0)->props.get_int("sample_count"), 4);
}

TEST(CornellBox, BothDialectsGiveIdenticalNormalsImages) {
    const Geometry mitsuba = load_geometry("cbox_mitsuba.xml");
    const Geometry nori = load_geometry("cbox_nori.xml");
    ASSERT_EQ(mitsuba.camera->resolution(), Vector2i(128, 128));
    ASSERT_EQ(nori.camera->resolution(), mitsuba.camera->resolution());
    const auto a = normals_image(mitsuba), b = normals_image(nori);
    int hits = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i], b[i]) << "pixel " << i % 128 << ", " << i / 128;
        hits += a[i].x() != 9;
    }
    EXPECT_GT(hits, 128 * 128 * 9 / 10);  // the box fills the view
}

TEST(CornellBox, RedWallOnTheLeftGreenOnTheRight) {
    const Geometry g = load_geometry("cbox_nori.xml");
    Intersection its;
    // Pixel (3, 64) is at the left edge: the left wall (normal +x, the red one).
    ASSERT_TRUE(g.accel->intersect(g.camera->generate_ray({3.5f, 64.5f}), its));
    EXPECT_LT((its.shading.n - Vector3f(1, 0, 0)).norm(), 1e-6f);
    ASSERT_TRUE(g.accel->intersect(g.camera->generate_ray({124.5f, 64.5f}), its));
    EXPECT_LT((its.shading.n - Vector3f(-1, 0, 0)).norm(), 1e-6f);
    // The top of the image shows the ceiling (normal -y), the bottom the floor.
    ASSERT_TRUE(g.accel->intersect(g.camera->generate_ray({64.5f, 1.5f}), its));
    EXPECT_LT((its.shading.n - Vector3f(0, -1, 0)).norm(), 1e-6f);
    ASSERT_TRUE(g.accel->intersect(g.camera->generate_ray({64.5f, 126.5f}), its));
    EXPECT_LT((its.shading.n - Vector3f(0, 1, 0)).norm(), 1e-6f);
    // The red wall's node really is the red one.
    const auto left = g.root->children_of("shape").at(3);
    EXPECT_NE(left->props.get_string("filename").find("left"), std::string::npos);
    EXPECT_GT(left->children_of("bsdf").at(0)->props.get_color("reflectance").x(), 0.5f);
}
