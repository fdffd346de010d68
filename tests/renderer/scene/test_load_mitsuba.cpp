// The Mitsuba 3 dialect: every element of the supported subset is parsed
// into the scene model, and every kind of bad input is rejected with its line.
#include "renderer/scene/scene.h"
#include "scene_test_util.h"

using namespace wb;
using namespace wb::test;

namespace {

std::shared_ptr<SceneNode> parse(const std::string& name, const std::string& xml, const SceneDefines& defines = {}) {
    return parse_scene_file(write_file(name, xml), defines);
}

// Wraps body lines in a Mitsuba scene; line 2 is the first body line.
std::string mitsuba(const std::string& body) { return "<scene version=\"3.0.0\">\n" + body + "\n</scene>\n"; }

const char* const full_scene = R"(<scene version="3.0.0">
    <default name="spp" value="8"/>
    <default name="w" value="64"/>
    <integrator type="path">
        <integer name="max_depth" value="$spp"/>
        <integer name="rr_depth" value="5"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <string name="fov_axis" value="smaller"/>
        <transform name="to_world">
            <lookat origin="0, 0, 5" target="0 0 0" up="0,1,0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$w"/>
            <integer name="height" value="32"/>
            <rfilter type="tent"/>
        </film>
    </sensor>
    <bsdf type="twosided" id="shared">
        <bsdf type="diffuse" name="inner">
            <rgb name="reflectance" value="0.2, 0.4, 0.6"/>
        </bsdf>
    </bsdf>
    <shape type="obj">
        <string name="filename" value="meshes/thing.obj"/>
        <boolean name="face_normals" value="true"/>
        <boolean name="flip_normals" value="false"/>
        <ref id="shared"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1" y="2" z="3"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughconductor">
            <float name="alpha" value="0.1"/>
            <vector name="some_vector" value="1 0 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="1"/>
        </emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <translate x="1"/>
            <scale value="2"/>
            <rotate y="1" angle="90"/>
            <matrix value="1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1"/>
        </transform>
    </shape>
    <shape type="cube"/>
    <emitter type="point">
        <point name="position" value="0, 3, 0"/>
        <rgb name="intensity" value="10, 10, 10"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.1"/>
    </emitter>
</scene>
)";

}  // namespace

TEST(LoadMitsuba, ParsesEveryElementOfTheSubset) {
    const auto root = parse("full.xml", full_scene);
    EXPECT_EQ(root->category, "scene");
    ASSERT_EQ(root->children.size(), 9u);

    const auto integrator = root->children_of("integrator").at(0);
    EXPECT_EQ(integrator->type, "path");
    EXPECT_EQ(integrator->props.get_int("max_depth"), 8);  // $spp substituted
    EXPECT_EQ(integrator->props.get_int("rr_depth"), 5);
    EXPECT_EQ(integrator->location().line, 4);

    const auto sensor = root->children_of("sensor").at(0);
    EXPECT_EQ(sensor->type, "perspective");
    EXPECT_FLOAT_EQ(sensor->props.get_float("fov"), 45.0f);
    EXPECT_EQ(sensor->props.get_string("fov_axis"), "smaller");
    EXPECT_TRUE(sensor->props.get_transform("to_world").apply_point({0, 0, 0}).isApprox(Vector3f(0, 0, 5)));
    const auto sampler = sensor->children_of("sampler").at(0);
    EXPECT_EQ(sampler->props.get_int("sample_count"), 8);
    const auto film = sensor->children_of("film").at(0);
    EXPECT_EQ(film->type, "hdrfilm");
    EXPECT_EQ(film->props.get_int("width"), 64);
    EXPECT_EQ(film->props.get_int("height"), 32);
    EXPECT_EQ(film->children_of("rfilter").at(0)->type, "tent");

    const auto shapes = root->children_of("shape");
    ASSERT_EQ(shapes.size(), 4u);
    EXPECT_EQ(shapes[0]->type, "obj");
    EXPECT_EQ(shapes[0]->props.get_string("filename"), "meshes/thing.obj");
    EXPECT_TRUE(shapes[0]->props.get_bool("face_normals"));
    EXPECT_FALSE(shapes[0]->props.get_bool("flip_normals"));
    // The reference attaches the very node declared with id="shared".
    const auto shared = root->children_of("bsdf").at(0);
    EXPECT_EQ(shapes[0]->children_of("bsdf").at(0), shared);
    EXPECT_EQ(shared->id, "shared");
    EXPECT_EQ(shared->type, "twosided");
    const auto inner = shared->children_of("bsdf").at(0);
    EXPECT_EQ(inner->name, "inner");
    EXPECT_TRUE(inner->props.get_color("reflectance").isApprox(Color3f(0.2f, 0.4f, 0.6f)));

    EXPECT_TRUE(shapes[1]->props.get_vector("center").isApprox(Vector3f(1, 2, 3)));
    EXPECT_FLOAT_EQ(shapes[1]->props.get_float("radius"), 0.5f);
    const auto rough = shapes[1]->children_of("bsdf").at(0);
    EXPECT_EQ(rough->type, "roughconductor");  // BSDF types are parsed generically
    EXPECT_TRUE(rough->props.get_vector("some_vector").isApprox(Vector3f(1, 0, 0)));
    const auto area = shapes[1]->children_of("emitter").at(0);
    EXPECT_EQ(area->type, "area");
    EXPECT_TRUE(area->props.get_color("radiance").isApprox(Color3f(1, 1, 1)));

    // translate, then scale, then rotate (each applied after the previous).
    const Transform t = shapes[2]->props.get_transform("to_world");
    const Transform expected = Transform::translate({1, 0, 0})
                                   .then(Transform::scale({2, 2, 2}))
                                   .then(Transform::rotate({0, 1, 0}, 90));
    EXPECT_LT((t.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-6f);
    EXPECT_EQ(shapes[3]->type, "cube");

    const auto emitters = root->children_of("emitter");
    ASSERT_EQ(emitters.size(), 2u);
    EXPECT_EQ(emitters[0]->type, "point");
    EXPECT_TRUE(emitters[0]->props.get_vector("position").isApprox(Vector3f(0, 3, 0)));
    EXPECT_TRUE(emitters[0]->props.get_color("intensity").isApprox(Color3f(10, 10, 10)));
    EXPECT_EQ(emitters[1]->type, "constant");
}

TEST(LoadMitsuba, DefinesOverrideDefaults) {
    const auto root = parse("defines.xml", full_scene, {{"spp", "32"}});
    const auto sensor = root->children_of("sensor").at(0);
    EXPECT_EQ(sensor->children_of("sampler").at(0)->props.get_int("sample_count"), 32);
    EXPECT_EQ(sensor->children_of("film").at(0)->props.get_int("width"), 64);
}

TEST(LoadMitsuba, PropertyTypesAndVectorForms) {
    const auto root = parse("props.xml", mitsuba(R"(<integrator type="depth">
    <integer name="i" value="-3"/>
    <float name="f" value="2.5e-1"/>
    <boolean name="b" value="TRUE"/>
    <string name="s" value="hello world"/>
    <rgb name="c" value="0.1 0.2 0.3"/>
    <point name="p" value="1,2,3"/>
    <vector name="v" y="4"/>
    <transform name="t"><scale x="2" z="3"/><rotate value="0, 0, 1" angle="90"/></transform>
</integrator>)"));
    const auto& props = root->children.at(0)->props;
    EXPECT_EQ(props.get_int("i"), -3);
    EXPECT_FLOAT_EQ(props.get_float("f"), 0.25f);
    EXPECT_TRUE(props.get_bool("b"));
    EXPECT_EQ(props.get_string("s"), "hello world");
    EXPECT_TRUE(props.get_color("c").isApprox(Color3f(0.1f, 0.2f, 0.3f)));
    EXPECT_TRUE(props.get_vector("p").isApprox(Vector3f(1, 2, 3)));
    EXPECT_TRUE(props.get_vector("v").isApprox(Vector3f(0, 4, 0)));
    // scale (2, 1, 3) then rotate 90 degrees about z: x -> 2y.
    EXPECT_LT((props.get_transform("t").apply_vector({1, 0, 0}) - Vector3f(0, 2, 0)).norm(), 1e-6f);
    EXPECT_EQ(props.location_of("c").line, 7);
}

TEST(LoadMitsuba, RejectsMalformedXmlWithItsLine) {
    expect_scene_error("bad_xml.xml", mitsuba("<integrator type=\"depth\">\n</sensor>"),
                       "malformed XML", 3, SceneStage::Parse);
}

TEST(LoadMitsuba, ATextureNamesTheParameterItStandsFor) {
    expect_scene_error("texture.xml",
                       mitsuba("<shape type=\"cube\">\n<bsdf type=\"diffuse\">\n"
                               "<texture type=\"bitmap\" name=\"reflectance\"/>\n</bsdf>\n</shape>"),
                       "<texture type=\"bitmap\"> is not supported: parameter 'reflectance' of <bsdf type=\"diffuse\"> "
                       "must be a constant",
                       4, SceneStage::Parse);
}

TEST(LoadMitsuba, RejectsUnknownTagsAndTypes) {
    expect_scene_error("tag.xml", mitsuba("<integrator type=\"depth\"/>\n<medium type=\"x\"/>"),
                       "unknown element <medium>", 3, SceneStage::Parse);
    expect_scene_error("stype.xml", mitsuba("<shape type=\"cylinder\"/>"),
                       "unknown <shape> type 'cylinder': expected obj, rectangle, cube, sphere or disk", 2,
                       SceneStage::Parse);
    expect_scene_error("itype.xml", mitsuba("<integrator type=\"bdpt\"/>"),
                       "unknown <integrator> type 'bdpt'", 2, SceneStage::Parse);
    expect_scene_error("spectrum.xml", mitsuba("<shape type=\"cube\">\n<spectrum name=\"x\" value=\"1\"/>\n</shape>"),
                       "unknown element <spectrum>", 3, SceneStage::Parse);
    expect_scene_error("ttag.xml", mitsuba("<shape type=\"cube\"><transform name=\"to_world\">\n<shear/></transform></shape>"),
                       "unknown transform element <shear>", 3, SceneStage::Parse);
}

TEST(LoadMitsuba, RejectsMisplacedObjects) {
    expect_scene_error("film.xml", mitsuba("<film type=\"hdrfilm\"/>"),
                       "<film> is not allowed inside <scene>", 2, SceneStage::Parse);
    expect_scene_error("area.xml", mitsuba("<emitter type=\"area\"/>"),
                       "area emitter belongs inside a <shape>", 2, SceneStage::Parse);
    expect_scene_error("point.xml", mitsuba("<shape type=\"cube\">\n  <emitter type=\"point\"/></shape>"),
                       "point and constant emitters directly inside <scene>", 3, SceneStage::Parse);
    expect_scene_error("default.xml", mitsuba("<shape type=\"cube\">\n<default name=\"a\" value=\"1\"/></shape>"),
                       "<default> belongs directly inside <scene>", 3, SceneStage::Parse);
}

TEST(LoadMitsuba, RejectsBadReferencesAndIds) {
    expect_scene_error("ref.xml", mitsuba("<shape type=\"cube\">\n    <ref id=\"nothing\"/>\n</shape>"),
                       "<ref id=\"nothing\"/> refers to an unknown id", 3, SceneStage::Parse);
    expect_scene_error("dup.xml", mitsuba("<bsdf type=\"diffuse\" id=\"a\"/>\n<bsdf type=\"diffuse\" id=\"a\"/>"),
                       "the id 'a' is used twice", 3, SceneStage::Parse);
    expect_scene_error("badref.xml", mitsuba("<shape type=\"cube\" id=\"c\"/>\n<shape type=\"cube\"><ref id=\"c\"/></shape>"),
                       "<ref> is not allowed inside <shape>", 3, SceneStage::Parse);
}

TEST(LoadMitsuba, RejectsBadValues) {
    expect_scene_error("int.xml", mitsuba("<integrator type=\"path\">\n<integer name=\"max_depth\" value=\"2.5\"/></integrator>"),
                       "cannot parse '2.5' in <integer>: expected an integer", 3, SceneStage::Parse);
    expect_scene_error("float.xml", mitsuba("<shape type=\"sphere\">\n<float name=\"radius\" value=\"abc\"/></shape>"),
                       "expected numbers separated by commas or spaces", 3, SceneStage::Parse);
    expect_scene_error("nan.xml", mitsuba("<shape type=\"sphere\">\n\n<float name=\"radius\" value=\"nan\"/></shape>"),
                       "cannot parse 'nan'", 4, SceneStage::Parse);
    expect_scene_error("bool.xml", mitsuba("<shape type=\"cube\">\n<boolean name=\"flip_normals\" value=\"yes\"/></shape>"),
                       "expected true or false", 3, SceneStage::Parse);
    expect_scene_error("rgb.xml", mitsuba("<bsdf type=\"diffuse\">\n<rgb name=\"reflectance\" value=\"1 2\"/></bsdf>"),
                       "expected three numbers (r, g, b) or one", 3, SceneStage::Parse);
    expect_scene_error("vec.xml", mitsuba("<emitter type=\"point\">\n<point name=\"position\"/></emitter>"),
                       "<point> needs value=\"x, y, z\" or x=, y=, z= attributes", 3, SceneStage::Parse);
    expect_scene_error("matrix.xml", mitsuba("<shape type=\"cube\"><transform name=\"to_world\">\n<matrix value=\"1 2 3\"/></transform></shape>"),
                       "expected 16 numbers", 3, SceneStage::Parse);
    expect_scene_error("scale0.xml", mitsuba("<shape type=\"cube\"><transform name=\"to_world\">\n<scale value=\"0\"/></transform></shape>"),
                       "factors must be non-zero", 3, SceneStage::Parse);
    expect_scene_error("lookat.xml", mitsuba("<sensor type=\"perspective\"><transform name=\"to_world\">\n<lookat origin=\"0,0,0\" target=\"0,0,0\"/></transform></sensor>"),
                       "<lookat> needs a target different from its origin", 3, SceneStage::Parse);
    expect_scene_error("rotate.xml", mitsuba("<shape type=\"cube\"><transform name=\"to_world\">\n<rotate x=\"1\"/></transform></shape>"),
                       "<rotate> needs the attribute 'angle'", 3, SceneStage::Parse);
}

TEST(LoadMitsuba, RejectsMissingAttributesAndDuplicateProperties) {
    expect_scene_error("type.xml", mitsuba("<shape/>"), "<shape> needs the attribute 'type'", 2, SceneStage::Parse);
    expect_scene_error("name.xml", mitsuba("<shape type=\"cube\">\n<float value=\"1\"/></shape>"),
                       "<float> needs the attribute 'name'", 3, SceneStage::Parse);
    expect_scene_error("twice.xml", mitsuba("<shape type=\"sphere\">\n<float name=\"radius\" value=\"1\"/>\n<float name=\"radius\" value=\"2\"/></shape>"),
                       "property 'radius' is specified twice", 4, SceneStage::Parse);
}

TEST(LoadMitsuba, RejectsUndefinedParameters) {
    expect_scene_error("param.xml", mitsuba("<integrator type=\"path\">\n<integer name=\"max_depth\" value=\"$depth\"/></integrator>"),
                       "undefined parameter '$depth'", 3, SceneStage::Parse);
}

TEST(LoadMitsuba, SubstitutesParametersInAnyAttribute) {
    const auto root = parse("anyattr.xml", mitsuba(R"(<default name="kind" value="sphere"/>
<default name="r" value="2"/>
<shape type="$kind"><float name="radius" value="$r"/></shape>)"), {{"r", "3"}});
    const auto shape = root->children_of("shape").at(0);
    EXPECT_EQ(shape->type, "sphere");
    EXPECT_FLOAT_EQ(shape->props.get_float("radius"), 3.0f);
}

TEST(ParseScene, RejectsUnknownRootAndMissingFile) {
    expect_scene_error("root.xml", "<world/>\n", "unknown root element <world>", 1, SceneStage::Parse);
    expect_input_error([] { parse_scene_file((temp_dir() / "does_not_exist.xml").string()); }, "cannot open the scene file");
}

TEST(LoadMitsuba, TransformElementForms) {
    const auto root = parse("tforms.xml", mitsuba(R"(<integrator type="depth">
    <transform name="m3"><matrix value="0 -1 0, 1 0 0, 0 0 1"/></transform>
    <transform name="m4"><matrix value="1 0 0 5  0 1 0 6  0 0 1 7  0 0 0 1"/></transform>
    <transform name="look"><lookat origin="0, 0, 0" target="0, 0, -3"/></transform>
    <transform name="scale3"><scale value="1, 2, 3"/></transform>
    <transform name="translate"><translate value="1 2 3"/></transform>
    <transform name="empty"></transform>
</integrator>)"));
    const auto& props = root->children.at(0)->props;
    // 3x3 and 4x4 matrices are row-major.
    EXPECT_LT((props.get_transform("m3").apply_vector({1, 0, 0}) - Vector3f(0, 1, 0)).norm(), 1e-6f);
    EXPECT_LT((props.get_transform("m4").apply_point({0, 0, 0}) - Vector3f(5, 6, 7)).norm(), 1e-6f);
    // Without `up`, lookat still looks at the target with an orthonormal frame.
    const Transform look = props.get_transform("look");
    EXPECT_LT((look.apply_vector({0, 0, 1}) - Vector3f(0, 0, -1)).norm(), 1e-6f);
    EXPECT_NEAR(look.apply_vector({0, 1, 0}).dot(Vector3f(0, 0, -1)), 0.0f, 1e-6f);
    EXPECT_TRUE(props.get_transform("scale3").apply_vector({1, 1, 1}).isApprox(Vector3f(1, 2, 3)));
    EXPECT_TRUE(props.get_transform("translate").apply_point({0, 0, 0}).isApprox(Vector3f(1, 2, 3)));
    EXPECT_TRUE(props.get_transform("empty").matrix().isIdentity());
}
