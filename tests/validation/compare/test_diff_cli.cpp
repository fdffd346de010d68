// `warpbench diff` with idiff's exit codes.
#include "renderer/image/exr.h"

#include "../regress/cli_process.h"
#include "synthetic_render.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

namespace wb::testing {
namespace {

namespace fs = std::filesystem;

struct DiffFiles {
    fs::path dir, test, reference, perturbed, small;
};

DiffFiles write_files() {
    DiffFiles f;
    f.dir = fresh_directory("diff");
    const SyntheticScene scene{64, 0.1f, 1.0f};
    Image reference = render_synthetic(scene, 512, 1);
    f.test = f.dir / "test.exr";
    f.reference = f.dir / "reference.exr";
    f.perturbed = f.dir / "perturbed.exr";
    f.small = f.dir / "small.exr";
    write_exr(f.test.string(), render_synthetic(scene, 128, 2));
    write_exr(f.reference.string(), reference);
    for (int y = 16; y < 32; ++y)
        for (int x = 32; x < 48; ++x) reference.set_color(x, y, 1.05f * reference.color(x, y));
    write_exr(f.perturbed.string(), reference);
    write_exr(f.small.string(), render_synthetic({32, 0.1f, 1.0f}, 4, 1));
    return f;
}

TEST(DiffCli, ExitCodesFollowIdiff) {
    const DiffFiles f = write_files();
    ProcessResult r = run_warpbench("diff " + quoted(f.test) + " " + quoted(f.reference));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("relMSE"), std::string::npos);
    // The reference carries variance channels, so its noise can be taken out.
    EXPECT_NE(r.output.find("relMSE without the reference's noise "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("PASS (z)"), std::string::npos) << r.output;

    r = run_warpbench("diff " + quoted(f.test) + " " + quoted(f.perturbed) + " --out " + quoted(f.dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("FAILURE"), std::string::npos);
    EXPECT_TRUE(fs::exists(f.dir / "out/index.html"));
    // Two files compared: no render time, so no speed plot or equal-time table.
    const std::string page = read_text(f.dir / "out/index.html");
    EXPECT_NE(page.find("No case was rendered against a reference here."), std::string::npos);
    EXPECT_EQ(page.find("Equal time:"), std::string::npos);

    // One wild pixel: rejected, but 99.75 % of pixel-channels pass -- a warning.
    Image one_off = read_exr(f.test.string()).image;
    one_off.at(5, 7, 0) *= 10.0f;
    write_exr((f.dir / "one_off.exr").string(), one_off);
    r = run_warpbench("diff " + quoted(f.dir / "one_off.exr") + " " + quoted(f.reference));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("WARNING (z)"), std::string::npos) << r.output;

    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.small)).exit_code, 3);
    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.dir / "nowhere.exr")).exit_code, 4);

    // Threshold metrics: relMSE of the noisy test is about 1e-5 here.
    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.reference) + " --metric relmse --fail 1e-9").exit_code, 2);
    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.reference) + " --metric mae --fail 1 --warn 1e-9").exit_code, 1);
}

// Mean of the (R + G + B) of a PNG's image rows, the colour bar excluded.
double mean_brightness(const fs::path& png, int rows) {
    int w = 0, h = 0, n = 0;
    unsigned char* pixels = stbi_load(png.c_str(), &w, &h, &n, 3);
    if (!pixels) return -1;
    double sum = 0;
    for (int i = 0; i < 3 * w * rows; ++i) sum += pixels[i];
    stbi_image_free(pixels);
    return sum / (w * rows);
}

// Colour and variance in separate files, as other renderers write them.
void write_split(const Image& image, const fs::path& color, const fs::path& variance) {
    write_exr(color.string(), image.select(RgbChannels));
    const Image v = image.select(VarianceChannels);
    Image renamed(v.width(), v.height(), RgbChannels);
    for (int y = 0; y < v.height(); ++y)
        for (int x = 0; x < v.width(); ++x) renamed.set_color(x, y, v.color(x, y));
    write_exr(variance.string(), renamed);
}

// --test-variance / --ref-variance feed the z-test, its verdict and the
// p-value map of the written report.
TEST(DiffCli, SeparateVarianceFilesDriveTheZTest) {
    const DiffFiles f = write_files();
    write_split(read_exr(f.test.string()).image, f.dir / "t.exr", f.dir / "t_var.exr");
    write_split(read_exr(f.reference.string()).image, f.dir / "r.exr", f.dir / "r_var.exr");
    const std::string pair = quoted(f.dir / "t.exr") + " " + quoted(f.dir / "r.exr");

    // Without variance only float round-off is allowed: two noisy renders differ.
    ProcessResult r = run_warpbench("diff " + pair + " --metric z --out " + quoted(f.dir / "without"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("no variance channels"), std::string::npos) << r.output;

    const std::string variances = " --test-variance " + quoted(f.dir / "t_var.exr") + " --ref-variance " + quoted(f.dir / "r_var.exr");
    r = run_warpbench("diff " + pair + variances + " --out " + quoted(f.dir / "with"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("PASS (z)"), std::string::npos) << r.output;
    // Same verdict as the files that carry their variance channels.
    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.reference) + " --metric z").exit_code, 0);

    // Both p-value maps (the diff's own and the report's) show the difference.
    for (const char* map : {"pvalues.png", "cases/diff/pvalues.png"}) {
        const double with = mean_brightness(f.dir / "with" / map, 64), without = mean_brightness(f.dir / "without" / map, 64);
        ASSERT_GE(with, 0) << map;
        EXPECT_LT(with, 0.5 * without) << map << ": the variance files must calm the p-value map";
    }

    // Only the test's variance: the reference's noise (a fifth of the
    // total) is missing, so a few pixel-channels are rejected, yet the image
    // passes the 99.75 % rule: a warning.
    r = run_warpbench("diff " + pair + " --test-variance " + quoted(f.dir / "t_var.exr"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("WARNING (z)"), std::string::npos) << r.output;
    // Only the reference's variance: the test's noise is missing, and the
    // output says so and how to add it.
    r = run_warpbench("diff " + pair + " --ref-variance " + quoted(f.dir / "r_var.exr"));
    EXPECT_NE(r.output.find("the test has no variance channels: its own noise is not counted; render it with --variance"),
              std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("no variance channels: float round-off only"), std::string::npos) << r.output;
    // A variance file of another size is a size mismatch, a missing one a file error.
    EXPECT_EQ(run_warpbench("diff " + pair + " --ref-variance " + quoted(f.small)).exit_code, 3);
    EXPECT_EQ(run_warpbench("diff " + pair + " --ref-variance " + quoted(f.dir / "nowhere.exr")).exit_code, 4);
}

// The written error map is brightest where the reference was perturbed.
TEST(DiffCli, ErrorMapLocatesThePerturbedBlock) {
    const DiffFiles f = write_files();
    ASSERT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.perturbed) + " --out " + quoted(f.dir / "maps")).exit_code, 2);
    for (const char* map : {"error_AE.png", "pvalues.png"}) {
        int w = 0, h = 0, n = 0;
        unsigned char* pixels = stbi_load((f.dir / "maps" / map).c_str(), &w, &h, &n, 3);
        ASSERT_NE(pixels, nullptr) << map;
        ASSERT_EQ(w, 64);
        // Mean brightness inside the block against outside (the colour bar rows excluded).
        double inside = 0, outside = 0;
        int n_inside = 0, n_outside = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const unsigned char* p = pixels + 3 * (y * w + x);
                const double v = p[0] + p[1] + p[2];
                const bool in = x >= 32 && x < 48 && y >= 16 && y < 32;
                (in ? inside : outside) += v;
                ++(in ? n_inside : n_outside);
            }
        stbi_image_free(pixels);
        EXPECT_GT(inside / n_inside, 2.0 * outside / n_outside) << map;
    }
}

}  // namespace
}  // namespace wb::testing
