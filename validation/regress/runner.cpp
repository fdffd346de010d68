#include "validation/regress/runner.h"

#include "renderer/core/pcg32.h"
#include "validation/regress/references.h"

#include <fmt/ranges.h>

#include <filesystem>

namespace wb::regress {

namespace fs = std::filesystem;

std::string verdict_name(Verdict verdict) {
    switch (verdict) {
        case Verdict::Pass: return "pass";
        case Verdict::Fail: return "fail";
        case Verdict::Error: return "error";
    }
    return "error";
}

Verdict parse_verdict(const std::string& name) {
    if (name == "pass") return Verdict::Pass;
    if (name == "fail") return Verdict::Fail;
    if (name == "error") return Verdict::Error;
    throw InputError(fmt::format("unknown verdict '{}'", name));
}

void judge(const compare::ImagePair& images, CaseResult& r) {
    const compare::Comparison c = compare::compare(images, r.thresholds);
    r.metrics = c.metrics;
    r.pixel_channels = c.z_test.pixel_channels;
    r.rejected = c.z_test.rejected;
    r.pass_fraction = c.z_test.pass_fraction;
    r.significance = c.z_test.significance;
    r.min_p_value = c.z_test.min_p_value;
    r.efficiency = efficiency(c.metrics.relmse, r.seconds);
    std::vector<std::string> reasons;
    if (!c.z_test.passed) reasons.push_back(c.z_test.reason);
    if (r.max_relmse && c.metrics.relmse > *r.max_relmse)
        reasons.push_back(fmt::format("relMSE {:.3g} exceeds {:.3g}", c.metrics.relmse, *r.max_relmse));
    if (r.invalid_samples > 0) reasons.push_back(fmt::format("{} samples were NaN or infinite", r.invalid_samples));
    r.verdict = reasons.empty() ? Verdict::Pass : Verdict::Fail;
    r.reason = fmt::format("{}", fmt::join(reasons, "; "));
}

namespace {

// Seed of rung k of the progressive ladder; the last rung is the case's
// own render and keeps its seed.
uint64_t rung_seed(uint64_t seed, size_t k, size_t rungs) {
    return k + 1 == rungs ? seed : hash_combine(seed, mix_bits(uint64_t(k) + 1));
}

std::string save_render(const RunOptions& options, const std::string& file, const RenderResult& result,
                        const RenderSpec& spec) {
    fs::create_directories(options.renders_directory);
    const std::string path = (fs::path(options.renders_directory) / file).string();
    RenderAttributes attributes;
    attributes.spp = int(result.spp);
    attributes.seconds = float(result.seconds);
    attributes.seed = spec.seed;
    if (!spec.integrator.empty()) attributes.integrator = spec.integrator;
    write_exr(path, result.image, attributes);
    return path;
}

class CaseRun {
public:
    CaseRun(const SuiteCase& c, const SceneRenderer& renderer, const RunOptions& options)
        : case_(c), renderer_(renderer), options_(options) {
        result_.name = c.name;
        result_.scene = c.scene;
        result_.integrator = c.test.integrator.empty() ? "scene" : c.test.integrator;
        result_.kind = c.is_cross() ? "cross" : "reference";
        result_.reference_label = c.reference_label();
        result_.thresholds = c.thresholds;
        result_.max_relmse = c.max_relmse;
    }

    CaseResult run() {
        try {
            const Image reference = compared_image();
            const RenderResult test = render_test(reference);
            result_.spp = test.spp;
            result_.seconds = test.seconds;
            result_.invalid_samples = test.invalid_samples;
            result_.test_image = save_render(options_, case_.name + ".exr", test, case_.test);
            if (result_.convergence.empty()) result_.convergence.push_back({test.seconds, test.spp, 0});
            judge(compare::ImagePair(test.image, reference, result_.test_image, result_.reference_image), result_);
            if (!case_.progressive) result_.convergence.back().relmse = result_.metrics.relmse;
        } catch (const InputError& e) {
            result_.verdict = Verdict::Error;
            result_.reason = e.what();
        }
        return result_;
    }

private:
    // A render of the case; cancelled ones end the case before anything is written.
    RenderResult render(const RenderFunction& function, const Budget& budget, uint64_t seed) const {
        RenderResult result = render_within(function, budget, seed, options_.cancel);
        if (options_.cancel && options_.cancel->load()) throw Interrupted();
        return result;
    }

    void log(const std::string& what) const {
        if (options_.log) options_.log(fmt::format("{}: {}", case_.name, what));
    }

    // The reference image, or for a cross case the render by the other
    // integrator.
    Image compared_image() {
        if (case_.is_cross()) {
            log(fmt::format("render {} ({})", case_.against->integrator, case_.against->budget.to_string()));
            const RenderResult other =
                render(renderer_(case_, *case_.against), case_.against->budget, case_.against->seed);
            result_.reference_image = save_render(options_, case_.name + ".against.exr", other, *case_.against);
            return other.image;
        }
        if (options_.update_references) {
            log(fmt::format("update reference ({})", case_.reference_render.budget.to_string()));
            write_reference(case_, render(renderer_(case_, case_.reference_render), case_.reference_render.budget,
                                          case_.reference_render.seed));
        }
        result_.reference_image = *case_.reference;
        return load_reference(case_).image;
    }

    RenderResult render_test(const Image& reference) {
        const RenderFunction scene_render = renderer_(case_, case_.test);
        log(fmt::format("render {} ({}{})", result_.integrator, case_.test.budget.to_string(),
                        case_.progressive ? ", progressive" : ""));
        if (!case_.progressive) return render(scene_render, case_.test.budget, case_.test.seed);
        const std::vector<Budget> ladder = progressive_ladder(case_.test.budget);
        RenderResult rung;
        for (size_t k = 0; k < ladder.size(); ++k) {
            rung = render(scene_render, ladder[k], rung_seed(case_.test.seed, k, ladder.size()));
            // A time rung too short for one pass is a black image, not a point
            // of the estimator's convergence.
            if (rung.spp == 0) continue;
            const compare::ImagePair images(rung.image, reference, "render", result_.reference_image);
            result_.convergence.push_back({rung.seconds, rung.spp, compare::compute_metrics(images).relmse});
        }
        return rung;
    }

    const SuiteCase& case_;
    const SceneRenderer& renderer_;
    const RunOptions& options_;
    CaseResult result_;
};

}  // namespace

CaseResult run_case(const SuiteCase& c, const SceneRenderer& renderer, const RunOptions& options) {
    return CaseRun(c, renderer, options).run();
}

}  // namespace wb::regress
