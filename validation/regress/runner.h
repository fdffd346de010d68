// Running suite cases: render, compare, judge.
#pragma once

#include "validation/compare/comparison.h"
#include "validation/regress/budgeted_render.h"
#include "validation/regress/convergence.h"
#include "validation/regress/suite.h"

#include <atomic>
#include <exception>
#include <string>
#include <vector>

namespace wb::regress {

// error: the case could not be judged (missing or size-mismatched
// reference, unloadable scene) -- bad input, not a failed render.
enum class Verdict { Pass, Fail, Error };
std::string verdict_name(Verdict verdict);
Verdict parse_verdict(const std::string& name);

struct CaseResult {
    std::string name, scene, integrator;
    std::string kind;             // "reference" or "cross"
    std::string reference_label;  // what the render was compared against
    Verdict verdict = Verdict::Error;
    std::string reason;  // why it failed or erred; empty on pass
    uint32_t spp = 0;
    double seconds = 0;
    uint64_t invalid_samples = 0;
    compare::ZTestOptions thresholds;
    std::optional<double> max_relmse;
    compare::ImageMetrics metrics;
    // The z-test in numbers (its maps are recomputed by the report).
    size_t pixel_channels = 0, rejected = 0;
    double pass_fraction = 0, significance = 0, min_p_value = 1;
    double efficiency = 0;
    std::vector<ConvergencePoint> convergence;
    // EXR files of the test render and of what it was compared against, and
    // separate variance EXRs of either (`diff --test-variance`); empty when
    // the images carry their variance channels.
    std::string test_image, reference_image;
    std::string test_variance_image, reference_variance_image;
};

struct RunOptions {
    std::string renders_directory = "out/regress/renders";
    bool update_references = false;
    // Called before each render with a short description, for progress output.
    std::function<void(const std::string&)> log;
    // When set (Ctrl-C), the render in flight stops and run_case throws
    // Interrupted before writing anything of the unfinished case.
    const std::atomic<bool>* cancel = nullptr;
};

// The case was cancelled: it has no result, and nothing of it was written.
struct Interrupted : std::exception {
    const char* what() const noexcept override { return "interrupted"; }
};

CaseResult run_case(const SuiteCase& c, const SceneRenderer& renderer, const RunOptions& options);

// Judges a test image against its reference with the case's thresholds,
// filling the comparison fields and the verdict of `result`.
void judge(const compare::ImagePair& images, CaseResult& result);

}  // namespace wb::regress
