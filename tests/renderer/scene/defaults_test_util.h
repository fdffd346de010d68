// What the dialect-defaults tests (test_mitsuba_defaults.cpp,
// test_nori_defaults.cpp) share: the committed table, scenes built from XML
// text, tiny deterministic renders, and the check that omitting a parameter
// renders bit-identically to stating the dialect's default while a different
// value changes the image (the power check).
#pragma once

#include "renderer/render/render.h"
#include "renderer/scene/scene.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace wb::test::defaults {

using nlohmann::json;

// tests/data/<name>, parsed once per call site (keep the result in a static).
inline json load_table(const std::string& name, const std::string& how_to_make) {
    std::ifstream in(source_path("tests/data/" + name));
    EXPECT_TRUE(in.good()) << "tests/data/" << name << " is missing (" << how_to_make << ")";
    return json::parse(in);
}

inline std::string str(const json& j) { return j.is_null() ? std::string() : j.get<std::string>(); }

// "category plugin parameter", for messages.
inline std::string key(const json& r) {
    return fmt::format("{} {} {}", r.at("category").get<std::string>(), r.at("plugin").get<std::string>(),
                       r.at("parameter").is_null() ? std::string("(plugin)") : r.at("parameter").get<std::string>());
}

// Builds the scene of `xml` as if read from temp_dir()/subdir/name (relative
// paths, e.g. meshes, resolve there).
inline std::unique_ptr<Scene> build_scene(const std::string& xml, const std::string& subdir, const std::string& name) {
    const std::string path = (temp_dir() / subdir / name).string();
    return Scene::build(*parse_scene_string(xml, path));
}

// The scene's own spp and seed; renders are bit-reproducible.
inline std::vector<float> render_image(const Scene& scene) {
    RenderOptions options;
    options.spp = scene.settings().spp;
    options.seed = scene.settings().seed;
    options.with_variance = false;
    const RenderResult result = render(scene, options);
    const Image& image = result.image;
    return std::vector<float>(image.data(), image.data() + image.buffer_bytes() / sizeof(float));
}

inline bool same_setup(const Scene& a, const Scene& b) {
    return a.camera().resolution() == b.camera().resolution() && a.settings().spp == b.settings().spp &&
           a.settings().seed == b.settings().seed;
}

// The render check: `omitted` (parameter left out) and `given` (the default
// stated) must render bit-identically; `alt` (a different value; null: no
// power check) must not. Returns an empty string when it passes, else why not.
inline std::string compare_renders(const Scene& omitted, const Scene& given, const Scene* alt, const std::string& xml,
                                   const std::string& alt_xml) {
    if (!same_setup(omitted, given)) return "the resolution, spp or seed differ between the scene without and with " + xml;
    const std::vector<float> image = render_image(given);
    if (render_image(omitted) != image) return "the image without the element differs from the one with " + xml;
    if (alt && same_setup(*alt, given) && render_image(*alt) == image)
        return "power check failed: " + alt_xml + " renders the same image as the default";
    return {};
}

}  // namespace wb::test::defaults
