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
    EXPECT_NE(r.output.find("PASS (z)"), std::string::npos) << r.output;

    r = run_warpbench("diff " + quoted(f.test) + " " + quoted(f.perturbed) + " --out " + quoted(f.dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("FAILURE"), std::string::npos);
    EXPECT_TRUE(fs::exists(f.dir / "out/index.html"));

    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.small)).exit_code, 3);
    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.dir / "nowhere.exr")).exit_code, 4);

    // Threshold metrics: relMSE of the noisy test is about 1e-5 here.
    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.reference) + " --metric relmse --fail 1e-9").exit_code, 2);
    EXPECT_EQ(run_warpbench("diff " + quoted(f.test) + " " + quoted(f.reference) + " --metric mae --fail 1 --warn 1e-9").exit_code, 1);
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
