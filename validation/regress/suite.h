// A regression suite: the cases `warpbench regress` renders and compares.
//
// The file is JSON (scenes/suite.json is the shipped one):
//   { "defaults": { "seed": 1, "alpha": 0.01, "pass_fraction": 0.9975 },
//     "cases": [
//       { "name": "cbox-path", "scene": "cbox/cbox.xml", "integrator": "path",
//         "spp": 16,                      // or "seconds": 0.5 (time budget)
//         "reference": "cbox/ref-path.exr", "reference_spp": 1024,
//         "progressive": true },          // also log relMSE against time
//       { "name": "cbox-direct-vs-path", "scene": "cbox/cbox.xml",
//         "integrator": "direct", "spp": 64,
//         "against": { "integrator": "path", "spp": 256 } } ] }
// A case either has a reference image or is a cross-integrator case
// ("against"): two renders of one scene compared with the same test. Paths
// are relative to the suite file. Any case key may also appear in
// "defaults" (seed, alpha, pass_fraction, max_relmse, progressive, defines,
// block: compare the means of block x block pixel blocks, see
// compare::ZTestOptions::block_size; renderer: an external renderer).
#pragma once

#include "renderer/scene/scene.h"
#include "validation/compare/z_test.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wb::regress {

// How much to render: a sample count or a time budget (exactly one set).
struct Budget {
    uint32_t spp = 0;
    double seconds = 0;
    std::string to_string() const;
};

struct RenderSpec {
    std::string integrator;  // empty: the scene's own
    Budget budget;
    uint64_t seed = 1;
};

struct SuiteCase {
    std::string name;
    std::string scene;  // path (resolved against the suite's directory)
    SceneDefines defines;
    RenderSpec test;
    // Reference case: the image and how --update-references renders it.
    std::optional<std::string> reference;
    RenderSpec reference_render;
    // Cross-integrator case: the second render.
    std::optional<RenderSpec> against;
    compare::ZTestOptions thresholds;
    std::optional<double> max_relmse;  // an extra, optional failure criterion
    bool progressive = false;
    // "renderer": who renders the test image: "" (built in), "mitsuba",
    // "nori" or a command template (external_renderer.h); `warpbench
    // regress --renderer` overrides it.
    std::string renderer;

    bool is_cross() const { return against.has_value(); }
    // Display name of what the test is compared against.
    std::string reference_label() const;
};

struct Suite {
    std::string path;
    std::vector<SuiteCase> cases;
};

// Throws InputError naming the file and the offending case or key.
Suite load_suite(const std::string& path);
// The same from the file's text; `path` names it in errors and anchors its paths.
Suite parse_suite(const std::string& text, const std::string& path);

// Case names become file and CTest names: letters, digits, '.', '_', '-'.
bool is_valid_case_name(const std::string& name);

}  // namespace wb::regress
