#include "validation/regress/references.h"
#include "validation/regress/runner.h"

#include "../compare/synthetic_render.h"
#include "cli_process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <thread>

namespace wb::regress {
namespace {

namespace fs = std::filesystem;

// Renders the synthetic image instead of a scene; the integrator name picks
// a bias ("biased": +2 %), so that the runner's verdicts can be provoked.
RenderFunction synthetic_renderer(const SuiteCase&, const RenderSpec& spec) {
    const wb::testing::SyntheticScene scene{48, 0.1f, spec.integrator == "biased" ? 1.02f : 1.0f};
    return [scene](const RenderOptions& options) {
        SceneNode box;
        box.type = "box";
        const auto filter = create_filter(box);
        RenderTask task{{scene.size, scene.size}, filter.get(), [&](const Point2f& p, Sampler& sampler) -> Color3f {
                            const float u = sampler.next_1d();
                            return scene.bias * (1.0f + scene.noise * (u - 0.5f)) * wb::testing::smooth_pattern(p, scene.size);
                        }};
        return render(task, options);
    };
}

SuiteCase synthetic_case(const fs::path& dir, const std::string& integrator) {
    SuiteCase c;
    c.name = "synthetic-" + integrator;
    c.scene = "synthetic";
    c.test = {integrator, {128, 0}, 5};
    c.reference = (dir / "reference.exr").string();
    c.reference_render = {"unbiased", {512, 0}, 99};
    return c;
}

class Runner : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = wb::testing::fresh_directory("runner");
        options_.renders_directory = (dir_ / "renders").string();
        RunOptions update = options_;
        update.update_references = true;
        ASSERT_EQ(run_case(synthetic_case(dir_, "unbiased"), synthetic_renderer, update).verdict, Verdict::Pass);
    }
    fs::path dir_;
    RunOptions options_;
};

TEST_F(Runner, UpdateWritesReferenceAndSidecar) {
    const std::string reference = (dir_ / "reference.exr").string();
    EXPECT_EQ(read_exr(reference).attributes.spp, 512);
    const auto sidecar = nlohmann::json::parse(wb::testing::read_text(sidecar_path(reference)));
    EXPECT_EQ(sidecar.at("spp"), 512);
    EXPECT_EQ(sidecar.at("case"), "synthetic-unbiased");
}

TEST_F(Runner, UnbiasedRenderPassesAndBiasFails) {
    const CaseResult pass = run_case(synthetic_case(dir_, "unbiased"), synthetic_renderer, options_);
    EXPECT_EQ(pass.verdict, Verdict::Pass) << pass.reason;
    EXPECT_EQ(pass.spp, 128u);
    EXPECT_GT(pass.efficiency, 0);
    EXPECT_TRUE(fs::exists(pass.test_image));

    const CaseResult fail = run_case(synthetic_case(dir_, "biased"), synthetic_renderer, options_);
    EXPECT_EQ(fail.verdict, Verdict::Fail);
    EXPECT_NE(fail.reason.find("pixel-channels pass"), std::string::npos) << fail.reason;
    EXPECT_GT(fail.metrics.mean_luminance_test, 1.015 * fail.metrics.mean_luminance_reference);
}

TEST_F(Runner, ReferencesAreNeverTouchedWithoutUpdate) {
    const fs::path reference = dir_ / "reference.exr";
    const std::string before = wb::testing::read_text(reference);
    const auto time_before = fs::last_write_time(reference);
    run_case(synthetic_case(dir_, "biased"), synthetic_renderer, options_);
    EXPECT_EQ(wb::testing::read_text(reference), before);
    EXPECT_EQ(fs::last_write_time(reference), time_before);
}

TEST_F(Runner, ProgressiveLogsErrorFallingWithTime) {
    SuiteCase c = synthetic_case(dir_, "unbiased");
    c.progressive = true;
    const CaseResult r = run_case(c, synthetic_renderer, options_);
    ASSERT_EQ(r.convergence.size(), 8u);  // 1, 2, ..., 128 spp
    EXPECT_EQ(r.convergence.back().spp, 128u);
    // Error variance falls as 1/spp: 128 times the samples, far less error.
    EXPECT_LT(r.convergence.back().relmse, r.convergence.front().relmse / 30);
    EXPECT_DOUBLE_EQ(r.convergence.back().relmse, r.metrics.relmse);
}

TEST_F(Runner, TimeRungsTooShortForOnePassAreNotLogged) {
    // Each render first spends 0.15 s on setup, so the rungs of 0.05 s and
    // 0.1 s (1/16 and 1/8 of 0.8 s) end before their first pass.
    const SceneRenderer slow_start = [](const SuiteCase& c, const RenderSpec& spec) -> RenderFunction {
        const RenderFunction render = synthetic_renderer(c, spec);
        return [render](const RenderOptions& options) {
            std::this_thread::sleep_for(std::chrono::milliseconds(150));
            return render(options);
        };
    };
    SuiteCase c = synthetic_case(dir_, "unbiased");
    c.test.budget = {0, 0.8};
    c.progressive = true;
    const CaseResult r = run_case(c, slow_start, options_);
    ASSERT_FALSE(r.convergence.empty());
    EXPECT_LE(r.convergence.size(), 3u);
    for (const ConvergencePoint& p : r.convergence) EXPECT_GT(p.spp, 0u) << "a black rung at " << p.seconds << " s";
}

TEST_F(Runner, MissingReferenceIsAnErrorNamingIt) {
    SuiteCase c = synthetic_case(dir_, "unbiased");
    c.reference = (dir_ / "nowhere.exr").string();
    const CaseResult r = run_case(c, synthetic_renderer, options_);
    EXPECT_EQ(r.verdict, Verdict::Error);
    EXPECT_NE(r.reason.find("nowhere.exr"), std::string::npos);
    EXPECT_NE(r.reason.find("missing"), std::string::npos);
}

TEST_F(Runner, CrossIntegratorCaseUsesTheSameTest) {
    SuiteCase c = synthetic_case(dir_, "unbiased");
    c.reference.reset();
    c.against = RenderSpec{"unbiased", {128, 0}, 17};
    EXPECT_EQ(run_case(c, synthetic_renderer, options_).verdict, Verdict::Pass);
    c.test.integrator = "biased";
    EXPECT_EQ(run_case(c, synthetic_renderer, options_).verdict, Verdict::Fail);
}

}  // namespace
}  // namespace wb::regress
