#include "validation/cli/diff_command.h"

#include "validation/compare/comparison.h"
#include "validation/compare/verdict.h"
#include "validation/regress/results_json.h"
#include "validation/report/html_report.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace wb::cli {
namespace {

// OpenImageIO idiff's exit codes: 0, 1, 2 are the verdict (compare::Verdict), then these.
enum DiffExit { DiffSizeMismatch = 3, DiffFileError = 4 };

struct DiffArguments {
    std::string test, reference, test_variance, reference_variance, out;
    compare::VerdictOptions verdict;
};

// What the z-test counts as noise, when that is less than both images' noise.
const char* z_test_caveat(const compare::ImagePair& images) {
    if (!images.has_test_variance && !images.has_reference_variance) return " (no variance channels: float round-off only)";
    if (!images.has_test_variance) return " (the test has no variance channels: its own noise is not counted; render it with --variance)";
    return "";
}

void print(const compare::Comparison& c, const char* z_caveat) {
    const compare::ImageMetrics& m = c.metrics;
    std::printf("relMSE %.6g  MSE %.6g  MAE %.6g\n", m.relmse, m.mse, m.mae);
    if (m.relmse_without_reference_noise)
        std::printf("relMSE without the reference's noise %.6g (each term minus Var[ref] / (ref + 0.01)^2)\n",
                    *m.relmse_without_reference_noise);
    std::printf("max |error| %.6g at (%d, %d)\n", m.max_abs_error, m.max_error_x, m.max_error_y);
    std::printf("mean luminance %.6g (test) %.6g (reference)\n", m.mean_luminance_test, m.mean_luminance_reference);
    std::printf("z-test%s: %.3f %% of %zu pixel-channels pass at p >= %.3g (smallest p %.3g), %zu NaN/Inf\n",
                z_caveat, 100 * c.z_test.pass_fraction,
                c.z_test.pixel_channels, c.z_test.significance, c.z_test.min_p_value, c.z_test.nonfinite);
}

// The same images and page as a regress case, for one pair of files.
void write_outputs(const DiffArguments& args, const compare::ImagePair& images, const compare::Comparison& c) {
    compare::write_comparison_images(args.out, images, c);
    regress::CaseResult result;
    result.name = "diff";
    result.integrator = std::filesystem::path(args.test).filename().string();
    result.reference_label = std::filesystem::path(args.reference).filename().string();
    result.test_image = args.test;
    result.reference_image = args.reference;
    result.test_variance_image = args.test_variance;
    result.reference_variance_image = args.reference_variance;
    result.kind = "diff";
    regress::judge(images, result);
    const std::string index = report::write_html_report(args.out, {"", {result}}, nullptr);
    std::printf("report: %s\n", index.c_str());
}

int run_diff(DiffArguments args) {
    try {
        const Image test = compare::read_with_variance(args.test, args.test_variance);
        const Image reference = compare::read_with_variance(args.reference, args.reference_variance);
        const compare::ImagePair images(test, reference, args.test, args.reference);
        const std::string metric = compare::deciding_metric(images, args.verdict);
        const compare::Comparison c = compare::compare(images);
        print(c, z_test_caveat(images));
        if (!args.out.empty()) write_outputs(args, images, c);
        const compare::Verdict verdict = compare::judge(c, metric, args.verdict);
        std::printf("%s (%s)\n", compare::to_string(verdict), metric.c_str());
        return static_cast<int>(verdict);
    } catch (const compare::SizeMismatch& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return DiffSizeMismatch;
    } catch (const InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return DiffFileError;
    }
}

}  // namespace

Subcommand add_diff_command(CLI::App& app) {
    auto args = std::make_shared<DiffArguments>();
    CLI::App* cmd = app.add_subcommand("diff", "Compare a test EXR with a reference EXR");
    cmd->add_option("test", args->test, "test image (EXR)")->required();
    cmd->add_option("reference", args->reference, "reference image (EXR)")->required();
    cmd->add_option("--test-variance", args->test_variance,
                    "EXR with the variance of each test pixel mean (channels R, G, B or variance.R/G/B)");
    cmd->add_option("--ref-variance", args->reference_variance, "EXR with the variance of each reference pixel mean");
    cmd->add_option("--metric", args->verdict.metric, "what decides: z (default with variance), relmse (default otherwise), mse, mae")
        ->check(CLI::IsMember({"relmse", "mse", "mae", "z"}));
    cmd->add_option("--out", args->out, "write the images (PNG) and a one-case report here");
    cmd->add_option("--fail,--fail-relmse", args->verdict.fail, "failure threshold of relmse/mse/mae (default 1e-3)");
    cmd->add_option("--warn", args->verdict.warn, "warning threshold of relmse/mse/mae");
    cmd->footer("Exit codes (as idiff): 0 pass, 1 warn, 2 fail, 3 size mismatch, 4 file error.");
    return {cmd, [args] { return run_diff(*args); }};
}

}  // namespace wb::cli
