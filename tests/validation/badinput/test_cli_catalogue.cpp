// Bad-input catalogue through the real `warpbench` executable: each bad
// scene, suite, reference or output place exits with its code (2, or
// idiff's 3/4 for `diff`), prints "error: FILE[:LINE]: what was expected",
// leaves no partial file behind and changes no existing file.
#include "renderer/image/exr.h"
#include "tests/renderer/badinput/scene_cases.h"
#include "tests/validation/regress/cli_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <fstream>
#include <set>

namespace wb::testing {
namespace {

namespace fs = std::filesystem;

const std::string ExistingBytes = "an existing output, which must survive";

// Every file under `dir`, relative to it.
std::set<std::string> listing(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) names.insert(fs::relative(entry.path(), dir).string());
    return names;
}

void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// Runs `arguments` in `dir` (which holds `existing`, an output that must not
// change) and checks exit code, message, and that no file came or went.
void expect_rejected(const fs::path& dir, const std::string& arguments, int exit_code, const std::string& message,
                     const fs::path& existing) {
    const std::set<std::string> before = listing(dir);
    const ProcessResult r = run_process("cd " + quoted(dir) + " && '" + WARPBENCH_CLI + "' " + arguments);
    EXPECT_EQ(r.exit_code, exit_code) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in\n" << r.output;
    EXPECT_EQ(listing(dir), before) << "files appeared or disappeared:\n" << r.output;
    EXPECT_EQ(read_text(existing), ExistingBytes);
}

// ---- Scenes: every case of the catalogue, rendered -------------------------

class SceneCliCatalogue : public ::testing::TestWithParam<catalogue::SceneCase> {};

TEST_P(SceneCliCatalogue, ExitsTwoNamingFileAndLineAndWritesNothing) {
    const catalogue::SceneCase& c = GetParam();
    const fs::path dir = fresh_directory("cli-" + c.name);
    for (const catalogue::MeshFile& mesh : c.meshes) write(dir / mesh.name, mesh.text);
    const fs::path scene = dir / (c.name + ".xml");
    write(scene, c.xml);
    write(dir / "out.exr", ExistingBytes);
    expect_rejected(dir, "render " + quoted(scene) + " -o out.exr", 2, fmt::format("error: {}:{}: ", scene.string(), c.line),
                    dir / "out.exr");
    expect_rejected(dir, "render " + quoted(scene) + " -o new/out.exr", 2, c.message, dir / "out.exr");
}

INSTANTIATE_TEST_SUITE_P(Cases, SceneCliCatalogue, ::testing::ValuesIn(catalogue::scene_cases()),
                         [](const auto& info) { return info.param.name; });

// A scene that renders (32 x 32 normals of a sphere), for the output cases.
fs::path write_good_scene(const fs::path& dir) {
    write(dir / "good.xml", catalogue::mitsuba_scene(catalogue::sphere_with(""), "<integer name=\"width\" value=\"32\"/>"));
    return dir / "good.xml";
}

TEST(SceneCliCatalogueAccepted, TinyAlphaIsClampedWithAWarning) {
    const fs::path dir = fresh_directory("cli-alpha-tiny");
    write(dir / "tiny.xml", catalogue::mitsuba_scene(catalogue::sphere_with(
                                "<bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"1e-7\"/></bsdf>")));
    const ProcessResult r = run_warpbench("render " + quoted(dir / "tiny.xml") + " -o " + quoted(dir / "tiny.exr"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("tiny.xml:9: alpha = 1e-07 is below 0.0001 and was clamped"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir / "tiny.exr"));
}

// ---- Output places that cannot be written ---------------------------------

TEST(OutputCatalogue, ReadOnlyDirectory) {
    // We run as root, so permissions stop nothing; /proc takes no new files.
    const fs::path dir = fresh_directory("cli-readonly");
    const fs::path scene = write_good_scene(dir);
    write(dir / "out.exr", ExistingBytes);
    expect_rejected(dir, "render " + quoted(scene) + " -o /proc/warpbench.exr", 2, "error: /proc/warpbench.exr", dir / "out.exr");
    expect_rejected(dir, "render " + quoted(scene) + " -o /proc/warpbench/out.exr", 2,
                    "error: /proc/warpbench/out.exr: cannot create its directory",
                    dir / "out.exr");
}

TEST(OutputCatalogue, DirectoryThatIsAFile) {
    const fs::path dir = fresh_directory("cli-dir-is-file");
    const fs::path scene = write_good_scene(dir);
    write(dir / "out.exr", ExistingBytes);
    expect_rejected(dir, "render " + quoted(scene) + " -o out.exr/x.exr", 2, "error: out.exr/x.exr: cannot create its directory",
                    dir / "out.exr");
}

// A full disk: RLIMIT_FSIZE of a few KiB with SIGXFSZ ignored makes write()
// fail with EFBIG, as ENOSPC would, without needing a small file system.
std::string with_tiny_file_limit(const std::string& arguments) {
    return "sh -c \"ulimit -f 8; trap '' XFSZ; exec '" + std::string(WARPBENCH_CLI) + "' " + arguments + "\"";
}

TEST(OutputCatalogue, FullDiskKeepsTheExistingOutput) {
    const fs::path dir = fresh_directory("cli-full");
    write_good_scene(dir);
    write(dir / "out.exr", ExistingBytes);
    const std::set<std::string> before = listing(dir);
    const ProcessResult r =
        run_process("cd " + quoted(dir) + " && " + with_tiny_file_limit("render good.xml -o out.exr --variance --spp 2"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("error: out.exr: cannot write OpenEXR file"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
    EXPECT_EQ(listing(dir), before);
    EXPECT_EQ(read_text(dir / "out.exr"), ExistingBytes);
}

// ---- Suites ------------------------------------------------------------------

struct SuiteCase {
    std::string name, text;
    int line;             // 0: the message names the file only
    std::string message;  // what follows "suite.json[:line]: "
};


// `body` as the one case of a suite.
std::string one_case(const std::string& body) { return R"({"cases": [{"name": "a", )" + body + "}]}"; }

std::vector<SuiteCase> suite_cases() {
    const std::string ok_case = R"({"name": "a", "scene": ")" + SpheresScene + R"(", "spp": 4, "reference": "r.exr"})";
    const std::string base = R"("scene": "s.xml", "reference": "r.exr", )";
    return {
        {"empty", "", 1, "not valid JSON"},
        {"not_json", "{\n  \"cases\": [\n    {\"name\": \"a\",,}\n  ]\n}\n", 3, "not valid JSON"},
        {"number_overflow", one_case(R"("spp": 1e400)"), 0, "not valid JSON"},
        {"not_an_object", "[1, 2]", 0, "expected an object with a \"cases\" array"},
        {"cases_not_array", R"({"cases": {"name": "a"}})", 0, "expected an object with a \"cases\" array"},
        {"case_not_object", R"({"cases": [3]})", 0, "each case must be an object"},
        {"bad_name", R"({"cases": [{"name": "a b", "spp": 4}]})", 0, "case 'a b': needs a \"name\" of letters"},
        {"name_not_string", R"({"cases": [{"name": 7, "spp": 4}]})", 0, "needs a \"name\" of letters"},
        {"unknown_key", one_case(base + R"("spp": 4, "colour": 1)"), 0, "case 'a': unknown key \"colour\""},
        {"no_budget", one_case(base + R"("seed": 1)"), 0, "case 'a': needs exactly one positive budget"},
        {"two_budgets", one_case(base + R"("spp": 4, "seconds": 1)"), 0, "case 'a': needs exactly one positive budget"},
        {"negative_spp", one_case(base + R"("spp": -4)"), 0, "case 'a': \"spp\" must be a non-negative number"},
        {"fractional_spp", one_case(base + R"("spp": 2.5)"), 0, "case 'a': \"spp\" must be a whole number"},
        {"huge_spp", one_case(base + R"("spp": 1e20)"), 0, "case 'a': \"spp\" must be a whole number below 2^32"},
        {"string_alpha", one_case(base + R"("spp": 4, "alpha": "0.01")"), 0, "case 'a': \"alpha\" must be a non-negative number"},
        {"progressive_not_bool", one_case(base + R"("spp": 4, "progressive": "yes")"), 0,
         "case 'a': \"progressive\" must be true or false"},
        {"huge_block", one_case(base + R"("spp": 4, "block": 1e12)"), 0, "case 'a': \"block\" must be a whole number below 2^32"},
        {"zero_block", one_case(base + R"("spp": 4, "block": 0)"), 0, "case 'a': \"block\" must be at least 1"},
        {"defines_not_object", one_case(base + R"("spp": 4, "defines": [1])"), 0, "case 'a': \"defines\" must be an object"},
        {"defaults_not_object", R"({"defaults": 5, "cases": []})", 0, "\"defaults\" must be an object"},
        {"defaults_name", R"({"defaults": {"name": "x"}, "cases": []})", 0, "\"defaults\" cannot set \"name\""},
        {"no_scene", one_case(R"("spp": 4, "reference": "r.exr")"), 0, "case 'a': needs \"scene\""},
        {"reference_and_against", one_case(base + R"("spp": 4, "against": {"spp": 4})"), 0,
         "case 'a': needs exactly one of \"reference\""},
        {"twice", "{\"cases\": [" + ok_case + ", " + ok_case + "]}", 0, "case 'a' appears twice"},
    };
}

class SuiteCliCatalogue : public ::testing::TestWithParam<SuiteCase> {};

TEST_P(SuiteCliCatalogue, ExitsTwoNamingTheSuiteAndWritesNothing) {
    const SuiteCase& c = GetParam();
    const fs::path dir = fresh_directory("cli-suite-" + c.name);
    write(dir / "suite.json", c.text);
    write(dir / "out/results.json", ExistingBytes);
    const std::string where = c.line > 0 ? fmt::format("suite.json:{}: ", c.line) : "suite.json: ";
    expect_rejected(dir, "regress --suite suite.json --json out/results.json --report out/report", 2, "error: " + where + c.message,
                    dir / "out/results.json");
}

INSTANTIATE_TEST_SUITE_P(Cases, SuiteCliCatalogue, ::testing::ValuesIn(suite_cases()),
                         [](const auto& info) { return info.param.name; });

TEST(SuiteCliCatalogueFiles, MissingSuiteOrADirectory) {
    const fs::path dir = fresh_directory("cli-suite-files");
    write(dir / "keep.json", ExistingBytes);
    expect_rejected(dir, "regress --suite nowhere.json --json keep.json", 2, "error: nowhere.json: cannot open the suite file",
                    dir / "keep.json");
    fs::create_directories(dir / "adir");
    expect_rejected(dir, "regress --suite adir --json keep.json", 2, "error: adir: cannot open the suite file", dir / "keep.json");
}

// ---- References of another size or channel count -----------------------------

// A one-case suite whose reference is `reference` (written by the test).
fs::path write_reference_suite(const fs::path& dir) {
    const nlohmann::json suite{{"cases",
                                {{{"name", "a"}, {"scene", SpheresScene}, {"integrator", "normals"}, {"spp", 2},
                                  {"defines", {{"res", "16"}}}, {"reference", "refs/a.exr"}}}}};
    write(dir / "suite.json", suite.dump());
    return dir / "suite.json";
}

Image constant_image(int width, int height, const std::vector<std::string>& channels) {
    Image image(width, height, channels);
    std::fill_n(image.data(), static_cast<size_t>(width) * height * channels.size(), 0.5f);
    return image;
}

void expect_bad_reference(const std::string& name, const Image& reference, const std::string& message) {
    const fs::path dir = fresh_directory("cli-ref-" + name);
    write_reference_suite(dir);
    fs::create_directories(dir / "refs");
    write_exr((dir / "refs/a.exr").string(), reference);
    const std::string before = read_text(dir / "refs/a.exr");
    const ProcessResult r = run_process("cd " + quoted(dir) + " && '" + WARPBENCH_CLI + "' regress --quiet --suite suite.json");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in\n" << r.output;
    EXPECT_EQ(read_text(dir / "refs/a.exr"), before);
}

TEST(ReferenceCatalogue, RegressReferenceOfAnotherSize) {
    expect_bad_reference("size", constant_image(24, 16, RgbChannels), "size 24x16 does not match the 16x16");
}

TEST(ReferenceCatalogue, RegressReferenceOfAnotherChannelCount) {
    expect_bad_reference("channels", constant_image(16, 16, {"Y"}), "expected an image with channels R, G, B");
}

TEST(ReferenceCatalogue, DiffReferenceOfAnotherSizeOrChannelCount) {
    const fs::path dir = fresh_directory("cli-diff-ref");
    write_exr((dir / "test.exr").string(), constant_image(16, 16, RgbChannels));
    write_exr((dir / "wide.exr").string(), constant_image(24, 16, RgbChannels));
    write_exr((dir / "grey.exr").string(), constant_image(16, 16, {"Y"}));
    write(dir / "keep.txt", ExistingBytes);
    // idiff's codes: 3 size mismatch, 4 file error.
    expect_rejected(dir, "diff test.exr wide.exr", 3, "error: wide.exr: size 24x16 does not match the 16x16", dir / "keep.txt");
    expect_rejected(dir, "diff test.exr grey.exr", 4, "error: grey.exr: expected an image with channels R, G, B", dir / "keep.txt");
}

// ---- Regress outputs that cannot be written -----------------------------------

TEST(OutputCatalogue, RegressIntoAReadOnlyPlaceKeepsReferences) {
    const fs::path dir = fresh_directory("cli-regress-readonly");
    const fs::path suite = write_reference_suite(dir);
    ASSERT_EQ(run_process("cd " + quoted(dir) + " && '" + WARPBENCH_CLI + "' regress --quiet --update-references --suite suite.json "
                          "--renders-dir renders").exit_code, 0);
    const std::string reference = read_text(dir / "refs/a.exr");
    const ProcessResult r = run_process("cd " + quoted(dir) + " && '" + WARPBENCH_CLI +
                                        "' regress --quiet --suite suite.json --renders-dir renders --json /proc/warpbench/r.json");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("error: /proc/warpbench/r.json"), std::string::npos) << r.output;
    EXPECT_EQ(read_text(dir / "refs/a.exr"), reference);
    EXPECT_FALSE(fs::exists("/proc/warpbench"));
}

}  // namespace
}  // namespace wb::testing
