// End-to-end tests of `warpbench render`: runs the real executable.
#include "renderer/image/exr.h"
#include "tests/validation/regress/cli_process.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace wb {
namespace {

namespace fs = std::filesystem;
using testing::contains;

using CliResult = testing::SplitProcessResult;

// A sphere of radius 1 at the origin, seen from 5 units down -z.
constexpr const char* SphereScene = R"(<scene version="3.0.0">
    <default name="res" value="32"/>
    <integrator type="normals"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0, -5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="4"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="24"/>
        </film>
    </sensor>
    <shape type="sphere">
        <point name="center" value="0, 0, 0"/>
        <float name="radius" value="1"/>
    </shape>
</scene>
)";

class RenderCommand : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               fmt::format("wb_cli_{}_{}", ::getpid(), ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        write("sphere.xml", SphereScene);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }

    // Runs `warpbench <args>` in the test directory (arguments are trusted,
    // single-quoted).
    CliResult run(const std::vector<std::string>& args) const {
        std::string command = fmt::format("cd '{}' && '{}'", dir_.string(), WARPBENCH_CLI);
        for (const auto& a : args) command += fmt::format(" '{}'", a);
        return testing::run_process_split(command, dir_);
    }

    fs::path dir_;
};


TEST_F(RenderCommand, HelpExplainsEveryOption) {
    const CliResult top = run({"--help"});
    EXPECT_EQ(top.exit_code, 0);
    EXPECT_TRUE(contains(top.out, "render")) << top.out;
    const CliResult help = run({"render", "--help"});
    EXPECT_EQ(help.exit_code, 0);
    for (const char* option : {"-o", "--spp", "--integrator", "--threads", "--seed", "-D", "--variance", "normals"})
        EXPECT_TRUE(contains(help.out, option)) << option << " missing from\n" << help.out;
}

TEST_F(RenderCommand, WritesExrAndPngWithAttributes) {
    const CliResult r = run({"render", "sphere.xml", "-o", "img/a.exr"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const ExrFile file = read_exr(path("img/a.exr"));
    EXPECT_EQ(file.image.width(), 32);
    EXPECT_EQ(file.image.height(), 24);
    EXPECT_EQ(file.image.channels(), RgbChannels);
    EXPECT_EQ(file.attributes.spp, 4);  // the scene's sample_count
    EXPECT_EQ(file.attributes.integrator, "normals");
    EXPECT_EQ(file.attributes.partial, false);
    EXPECT_EQ(file.attributes.seed, 0u);
    EXPECT_TRUE(fs::exists(path("img/a.png")));
    // The sphere faces the camera: the centre's normal is (0, 0, -1), so |n| = (0, 0, 1).
    EXPECT_NEAR(file.image.at(16, 12, 2), 1.0f, 0.05f);
    EXPECT_NEAR(file.image.at(0, 0, 2), 0.0f, 1e-6f);
    // One summary line: resolution, spp, seconds, throughput.
    EXPECT_TRUE(contains(r.out, "32x24")) << r.out;
    EXPECT_TRUE(contains(r.out, "4 spp")) << r.out;
    EXPECT_TRUE(contains(r.out, " s,")) << r.out;
    EXPECT_TRUE(contains(r.out, "samples/s")) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    // Not a terminal: plain progress lines, one per 10 %.
    EXPECT_TRUE(contains(r.err, "render: 100%")) << r.err;
}

TEST_F(RenderCommand, OptionsOverrideTheScene) {
    // -D before the scene file must not swallow it.
    const CliResult r = run({"render", "-D", "res=40", "sphere.xml", "-o", "d.exr", "--integrator", "depth", "--spp",
                             "2", "--seed", "99", "--variance", "--threads", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const ExrFile file = read_exr(path("d.exr"));
    EXPECT_EQ(file.image.width(), 40);
    EXPECT_EQ(file.attributes.spp, 2);
    EXPECT_EQ(file.attributes.seed, 99u);
    EXPECT_EQ(file.attributes.integrator, "depth");
    EXPECT_TRUE(file.image.has_channels(VarianceChannels));
    EXPECT_TRUE(file.image.has_channels({EffectiveSampleCountChannel}));
    // Distance from the camera to the front of the sphere along the centre ray.
    EXPECT_NEAR(file.image.at(20, 12, 0), 4.0f, 0.05f);
}

TEST_F(RenderCommand, DefaultOutputGoesToOutDirectory) {
    const CliResult r = run({"render", "sphere.xml", "--spp", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(path("out/sphere.exr")));
    EXPECT_TRUE(fs::exists(path("out/sphere.png")));
}

TEST_F(RenderCommand, ImageDoesNotDependOnThreadCount) {
    ASSERT_EQ(run({"render", "sphere.xml", "-o", "t1.exr", "--threads", "1", "--variance"}).exit_code, 0);
    ASSERT_EQ(run({"render", "sphere.xml", "-o", "t2.exr", "--threads", "2", "--variance"}).exit_code, 0);
    const Image a = read_exr(path("t1.exr")).image, b = read_exr(path("t2.exr")).image;
    ASSERT_EQ(a.channels(), b.channels());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * a.width() * a.height() * a.channel_count()), 0);
}

// The "done when" of the foundation issue: both shipped Cornell boxes render
// with --integrator normals, to the same image.
TEST_F(RenderCommand, BothCornellBoxDialectsRenderTheSameNormals) {
    const std::string cbox = std::string(WARPBENCH_SOURCE_DIR) + "/scenes/cbox/";
    ASSERT_EQ(run({"render", cbox + "cbox_mitsuba.xml", "--integrator", "normals", "--spp", "2", "-o", "m.exr"}).exit_code, 0);
    ASSERT_EQ(run({"render", cbox + "cbox_nori.xml", "--integrator", "normals", "--spp", "2", "-o", "n.exr"}).exit_code, 0);
    const Image m = read_exr(path("m.exr")).image, n = read_exr(path("n.exr")).image;
    ASSERT_EQ(m.width(), n.width());
    ASSERT_EQ(m.height(), n.height());
    float max_difference = 0;
    for (int y = 0; y < m.height(); ++y)
        for (int x = 0; x < m.width(); ++x)
            max_difference = std::max(max_difference, (m.color(x, y) - n.color(x, y)).abs().maxCoeff());
    EXPECT_LE(max_difference, 1e-6f);
    EXPECT_TRUE(fs::exists(path("m.png")) && fs::exists(path("n.png")));
}

void expect_input_error(const CliResult& r, const std::string& message) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "error: ")) << r.err;
    EXPECT_TRUE(contains(r.err, message)) << "expected '" << message << "' in\n" << r.err;
}

TEST_F(RenderCommand, BadInputExitsWithTwoAndWritesNothing) {
    write("broken.xml", "<scene version=\"3.0.0\">\n  <shape type=\"sphere\">\n</scene>\n");
    expect_input_error(run({"render", "broken.xml", "-o", "x.exr"}), "broken.xml");
    expect_input_error(run({"render", "missing.xml", "-o", "x.exr"}), "missing.xml");
    expect_input_error(run({"render", "sphere.xml", "-o", "x.exr", "--integrator", "photon_magic"}), "photon_magic");
    expect_input_error(run({"render", "sphere.xml", "-o", "x.exr", "-D", "=3"}), "-D expects name=value");
    expect_input_error(run({"render", "sphere.xml", "-o", "x.png"}), "must end in .exr");
    expect_input_error(run({"render", "sphere.xml", "-o", "/proc/no/x.exr"}), "/proc/no/x.exr");
    EXPECT_EQ(run({"render", "sphere.xml", "--spp", "0"}).exit_code, 2);
    EXPECT_EQ(run({"render", "sphere.xml", "--threads", "-1"}).exit_code, 2);
    EXPECT_EQ(run({"render"}).exit_code, 2);
    EXPECT_FALSE(fs::exists(path("x.exr")));
    EXPECT_FALSE(fs::exists(path("x.png")));
    EXPECT_FALSE(fs::exists(path("out")));
}

// Ctrl-C: the complete passes are written, marked partial, exit code 130.
TEST_F(RenderCommand, InterruptWritesPartialImage) {
    // Far more samples than the test waits for: only Ctrl-C ends it in time.
    const pid_t pid = testing::spawn_warpbench(dir_, {"render", "sphere.xml", "-o", "p.exr", "--spp", "100000000"},
                                               "/dev/null");
    ASSERT_GE(pid, 0);
    // Passes start at 1 spp and double, so some are complete by now.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ASSERT_EQ(testing::interrupt_and_wait(pid, 30), 130) << "SIGINT must stop the render within 30 s with code 130";
    const ExrFile file = read_exr(path("p.exr"));
    EXPECT_EQ(file.attributes.partial, true);
    ASSERT_TRUE(file.attributes.spp.has_value());
    EXPECT_GT(*file.attributes.spp, 0);
    EXPECT_LT(*file.attributes.spp, 100000000);
    EXPECT_NEAR(file.image.at(16, 12, 2), 1.0f, 0.05f);
    EXPECT_TRUE(fs::exists(path("p.png")));
}

}  // namespace
}  // namespace wb
