// The bad-input catalogue of scene files (issue 7): every malformed scene,
// and every NaN, infinite, negative or degenerate parameter, with the
// message and line its error must carry. The library test
// (test_scene_catalogue.cpp) loads each one; the CLI test
// (tests/validation/badinput/test_cli_catalogue.cpp) renders each one with
// the real `warpbench` and expects exit code 2 and no file touched.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace wb::catalogue {

// A mesh file written beside the scene.
struct MeshFile {
    std::string name, text;
};

struct SceneCase {
    std::string name;  // also the scene's file name, <name>.xml
    std::string xml;
    std::string message;  // a substring of the error
    int line;             // the line of the scene file the error names
    std::vector<MeshFile> meshes = {};
};

// Test names print as the case name.
inline void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name; }

// A Mitsuba scene of an 8 x 8 film seeing the origin; `body` starts on line 8.
inline std::string mitsuba_scene(const std::string& body, const std::string& film = "<integer name=\"width\" value=\"8\"/>",
                                 const std::string& fov = "40") {
    return "<scene version=\"3.0.0\">\n"
           "<integrator type=\"normals\"/>\n"
           "<sensor type=\"perspective\">\n"
           "<float name=\"fov\" value=\"" + fov + "\"/>\n"
           "<transform name=\"to_world\"><lookat origin=\"0, 0, 5\" target=\"0, 0, 0\" up=\"0, 1, 0\"/></transform>\n"
           "<film type=\"hdrfilm\">" + film + "<integer name=\"height\" value=\"8\"/></film>\n"
           "</sensor>\n" + body + "\n</scene>\n";
}

// The same in the Nori dialect; `body` starts on line 7.
inline std::string nori_scene(const std::string& body) {
    return "<scene>\n"
           "<integrator type=\"normals\"/>\n"
           "<camera type=\"perspective\">\n"
           "<integer name=\"width\" value=\"8\"/><integer name=\"height\" value=\"8\"/>\n"
           "<transform name=\"toWorld\"><lookat origin=\"0, 0, 5\" target=\"0, 0, 0\" up=\"0, 1, 0\"/></transform>\n"
           "</camera>\n" + body + "\n</scene>\n";
}

inline std::string replace_first(std::string text, const std::string& what, const std::string& by) {
    return text.replace(text.find(what), what.size(), by);
}

inline std::string sphere_with(const std::string& inside) { return "<shape type=\"sphere\">\n" + inside + "</shape>"; }

inline std::string mesh_shape(const std::string& file, const std::string& inside = "") {
    return "<shape type=\"obj\">\n<string name=\"filename\" value=\"" + file + "\"/>" + inside + "</shape>";
}

inline std::string area_light(const std::string& radiance = "1, 1, 1") {
    return "<emitter type=\"area\"><rgb name=\"radiance\" value=\"" + radiance + "\"/></emitter>";
}

inline const std::vector<SceneCase>& scene_cases() {
    static const std::vector<SceneCase> cases{
        // Malformed files.
        {"empty_file", "", "malformed XML", 1},
        {"malformed_xml", mitsuba_scene("<shape type=\"sphere\">\n</sensor>"), "malformed XML", 9},
        {"nori_malformed_xml", nori_scene("<mesh type=\"obj\">\n<string name=\"filename\" value=\"a.obj\">\n</mesh>"), "malformed XML", 9},
        {"unknown_root", "<world/>\n", "unknown root element <world>", 1},
        {"no_sensor", "<scene version=\"3.0.0\">\n<integrator type=\"normals\"/>\n</scene>\n", "the scene has no sensor", 1},
        // Unknown tags and plugins.
        {"unknown_tag", mitsuba_scene("<medium type=\"fog\"/>"), "<medium>", 8},
        {"nori_unknown_tag", nori_scene("<medium type=\"fog\"/>"), "<medium>", 7},
        {"unknown_shape", mitsuba_scene("<shape type=\"cylinder\"/>"), "unknown <shape> type 'cylinder'", 8},
        {"unknown_bsdf", mitsuba_scene(sphere_with("<bsdf type=\"velvet\"/>")), "unknown bsdf type 'velvet'", 9},
        {"nori_unknown_bsdf", nori_scene("<mesh type=\"obj\"><string name=\"filename\" value=\"quad.obj\"/>\n<bsdf type=\"velvet\"/></mesh>"),
         "unknown bsdf type 'velvet'", 8, {{"quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nf 1 2 3\n"}}},
        {"unknown_emitter", mitsuba_scene("<emitter type=\"laser\"/>"), "unknown <emitter> type 'laser'", 8},
        // Wrong property types and values.
        {"wrong_property_type", mitsuba_scene(sphere_with("<string name=\"radius\" value=\"big\"/>")),
         "property 'radius' has type string, expected float", 9},
        {"not_a_number", mitsuba_scene(sphere_with("<float name=\"radius\" value=\"abc\"/>")), "abc", 9},
        {"missing_required_property", mitsuba_scene("<shape type=\"obj\"/>"), "missing required property 'filename'", 8},
        // Missing and unreadable meshes.
        {"missing_mesh", mitsuba_scene(mesh_shape("nope.obj")), "cannot open the mesh file", 9},
        {"nori_missing_mesh", nori_scene("<mesh type=\"obj\">\n<string name=\"filename\" value=\"nope.obj\"/></mesh>"),
         "cannot open the mesh file", 8},
        {"mesh_is_a_directory", mitsuba_scene(mesh_shape(".")), "cannot open the mesh file", 9},
        {"mesh_without_faces", mitsuba_scene(mesh_shape("points.obj")), "holds no faces", 9, {{"points.obj", "v 0 0 0\nv 1 0 0\n"}}},
        {"mesh_face_out_of_range", mitsuba_scene(mesh_shape("far.obj")), "face referring to", 9,
         {{"far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"}}},
        // NaN, infinite and negative parameters.
        {"nan_radius", mitsuba_scene(sphere_with("<float name=\"radius\" value=\"nan\"/>")), "radius", 9},
        {"inf_radius", mitsuba_scene(sphere_with("<float name=\"radius\" value=\"inf\"/>")), "radius", 9},
        {"negative_radius", mitsuba_scene(sphere_with("<float name=\"radius\" value=\"-2\"/>")),
         "sphere radius -2 is invalid: expected a positive finite number", 9},
        {"nan_reflectance", mitsuba_scene(sphere_with("<bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"nan, 0, 0\"/></bsdf>")),
         "reflectance", 9},
        {"negative_reflectance", mitsuba_scene(sphere_with("<bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"-0.5\"/></bsdf>")),
         "expected finite components in [0, 1]", 9},
        {"negative_radiance", mitsuba_scene(sphere_with(area_light("1, -1, 1"))), "must be finite and non-negative", 9},
        {"inf_radiance", mitsuba_scene(sphere_with(area_light("inf, 1, 1"))), "radiance", 9},
        {"nan_point_light", mitsuba_scene("<emitter type=\"point\">\n<rgb name=\"intensity\" value=\"nan\"/></emitter>"),
         "cannot parse 'nan' in <rgb>", 9},
        {"nan_position", mitsuba_scene("<emitter type=\"point\">\n<point name=\"position\" value=\"nan, 0, 0\"/></emitter>"), "position", 9},
        {"nan_fov", mitsuba_scene("", "<integer name=\"width\" value=\"8\"/>", "nan"), "fov", 4},
        {"negative_fov", mitsuba_scene("", "<integer name=\"width\" value=\"8\"/>", "-40"), "fov -40 is invalid", 4},
        {"nan_transform", mitsuba_scene(sphere_with("<transform name=\"to_world\"><translate x=\"nan\"/></transform>")), "nan", 9},
        {"negative_max_depth",
         replace_first(mitsuba_scene(""), "<integrator type=\"normals\"/>",
                       "<integrator type=\"path\">\n<integer name=\"max_depth\" value=\"-3\"/></integrator>"),
         "max_depth", 3},
        // Resolutions.
        {"zero_resolution", mitsuba_scene("", "<integer name=\"width\" value=\"0\"/>"), "film width 0 is invalid: expected 1 to 16384 pixels", 6},
        {"huge_resolution", mitsuba_scene("", "<integer name=\"width\" value=\"16385\"/>"), "film width 16385 is invalid", 6},
        // Roughness and index of refraction.
        {"alpha_zero", mitsuba_scene(sphere_with("<bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"0\"/></bsdf>")),
         "property 'alpha' = 0: expected a finite roughness > 0", 9},
        {"alpha_negative", mitsuba_scene(sphere_with("<bsdf type=\"roughdielectric\"><float name=\"alpha\" value=\"-0.1\"/></bsdf>")),
         "property 'alpha' = -0.1", 9},
        {"alpha_nan", mitsuba_scene(sphere_with("<bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"nan\"/></bsdf>")),
         "cannot parse 'nan' in <float>", 9},
        {"nori_alpha_zero", nori_scene("<mesh type=\"obj\"><string name=\"filename\" value=\"quad.obj\"/>\n<bsdf type=\"microfacet\"><float name=\"alpha\" value=\"0\"/></bsdf></mesh>"),
         "alpha", 8, {{"quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nf 1 2 3\n"}}},
        {"ior_zero", mitsuba_scene(sphere_with("<bsdf type=\"dielectric\"><float name=\"int_ior\" value=\"0\"/></bsdf>")), "int_ior", 9},
        {"ior_negative", mitsuba_scene(sphere_with("<bsdf type=\"roughdielectric\"><float name=\"int_ior\" value=\"-1.5\"/></bsdf>")),
         "int_ior", 9},
        {"exterior_ior_zero", mitsuba_scene(sphere_with("<bsdf type=\"dielectric\"><float name=\"ext_ior\" value=\"0\"/></bsdf>")), "ext_ior", 9},
        {"nori_ior_negative", nori_scene("<mesh type=\"obj\"><string name=\"filename\" value=\"quad.obj\"/>\n<bsdf type=\"dielectric\"><float name=\"intIOR\" value=\"-1\"/></bsdf></mesh>"),
         "ior", 8, {{"quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nf 1 2 3\n"}}},
        // Degenerate geometry.
        {"degenerate_triangles", mitsuba_scene(mesh_shape("flat.obj")), "has no surface area: every triangle is degenerate", 8,
         {{"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n"}}},
        {"zero_area_emitter", mitsuba_scene(mesh_shape("flat.obj", area_light())), "has no surface area", 8,
         {{"flat.obj", "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n"}}},
        {"zero_area_rectangle", mitsuba_scene("<shape type=\"rectangle\"><transform name=\"to_world\">\n<scale value=\"0\"/></transform>" + area_light() + "</shape>"),
         "scale", 9},
        {"nan_vertex", mitsuba_scene(mesh_shape("nan.obj")), "line 2: 'nan' in a 'v' line is not a finite number", 9,
         {{"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"}}},
        {"inf_normal", mitsuba_scene(mesh_shape("inf.obj")), "line 4: 'inf' in a 'vn' line is not a finite number", 9,
         {{"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn inf 0 1\nf 1//1 2//1 3//1\n"}}},
    };
    return cases;
}

}  // namespace wb::catalogue
