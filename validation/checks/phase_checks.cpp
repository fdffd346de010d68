#include "validation/checks/phase_checks.h"

#include "validation/checks/bsdf_tasks.h"
#include "validation/checks/lobe_domain.h"
#include "validation/checks/suite.h"
#include "validation/stats/integrate.h"
#include "validation/stats/normal.h"
#include "validation/stats/ttest.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace wb::checks {
namespace {

using stats::Vec3;

// Queries go to the phase function in batches of this many (one sample_n,
// pdf_n and eval_n call each: a numpy phase function gets arrays).
constexpr uint64_t BatchSize = 4096;
// sample() and pdf() compute the density from different float inputs (the
// sampled cosine, the direction built from it): at g = 0.999 the base
// (1 - g)^2 + 2 g (1 - mu) of HG is ~1e-6 and its relative rounding, times
// 3/2, reaches ~2e-4 (phase_formulas.h).
constexpr double RelativeTolerance = 1e-3;
constexpr double NormalisationTolerance = 2e-3;
constexpr double AbsurdValue = 1e9;
// The float rounding of a mean of unit-vector cosines: below this, a
// difference from the declared g is not evidence.
constexpr double MeanCosineSlack = 2e-6;

double relative_difference(double a, double b) {
    const double scale = std::max({std::abs(a), std::abs(b), 1e-30});
    return std::abs(a - b) / scale;
}

double now_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// n samples at wi with the variates of one 2D draw each.
std::vector<PhaseSample> draw(const PhaseFunction& phase, const Vector3f& wi, size_t n, IndependentSampler& sampler,
                              std::vector<Vector3f>& wis) {
    std::vector<Point2f> u(n);
    for (Point2f& v : u) v = sampler.next_2d();
    wis.assign(n, wi);
    std::vector<PhaseSample> out(n);
    phase.sample_n(n, wis.data(), u.data(), out.data());
    return out;
}

bool usable(const PhaseSample& s) { return s.pdf > 0 && std::isfinite(s.pdf) && s.wo.allFinite(); }

// The centre of the chart a sampler's lobe is binned in, and its width.
struct LobeChart {
    Vec3 centre;
    double k = 1;
};
LobeChart lobe_chart(const stats::SampleBatchFunction& sample, const Vector3f& wi, uint64_t seed) {
    const Vec3 forward = -wi.cast<double>(), backward = wi.cast<double>();
    const auto front = pilot_cone_spread(sample, forward, seed);
    if (!front) return {forward, 1.0};
    if (front->median <= 1) return {forward, front->median};
    const auto back = pilot_cone_spread(sample, backward, seed);
    return {backward, back ? back->median : 1.0};
}

std::string theta_label(const Vector3f& wi) { return fmt::format("theta={:.4g}", rad_to_deg(safe_acos(wi.z()))); }

}  // namespace

std::string PhaseSetup::label() const {
    std::string s = type;
    for (const auto& [k, v] : params) s += fmt::format(" {}={}", k, v);
    return s;
}

PhaseSetup make_phase_setup(const std::string& type, const PhaseParams& params) {
    PhaseSetup s;
    s.type = type;
    s.params = params;
    s.phase = create_phase(type, params);
    if (const auto entry = find_phase_entry(type)) s.plugin = entry->plugin;
    return s;
}

PhaseBudget phase_budget(bool quick) {
    return quick ? PhaseBudget{100'000, 5'000, 4'000} : PhaseBudget{250'000, 20'000, 20'000};
}

Chi2Case make_phase_case(const PhaseSetup& setup, const Vector3f& wi, uint64_t seed) {
    Chi2Case c;
    c.name = fmt::format("phase_chi2 {} {}", setup.label(), theta_label(wi));
    std::shared_ptr<const PhaseFunction> phase = setup.phase;
    c.sample = [phase, wi](IndependentSampler& sampler, size_t n, stats::SampleColumns& out) {
        thread_local std::vector<Vector3f> wis;
        const std::vector<PhaseSample> r = draw(*phase, wi, n, sampler, wis);
        for (size_t i = 0; i < n; ++i) {
            if (usable(r[i])) out.set_point(i, r[i].wo.x(), r[i].wo.y(), r[i].wo.z());
            else out.set_absorbed(i);
        }
    };
    c.pdf = [phase, wi](size_t n, const Vec3* d, double* out) {
        std::vector<Vector3f> wis(n, wi), wos(n);
        for (size_t i = 0; i < n; ++i) wos[i] = d[i].cast<float>().normalized();
        std::vector<float> values(n);
        phase->pdf_n(n, wis.data(), wos.data(), values.data());
        std::copy(values.begin(), values.end(), out);
    };
    const LobeChart chart = lobe_chart(c.sample, wi, seed);
    c.domain = stats::make_warped_sphere_domain(chart.centre, chart.k);
    set_resolution(c, 20);
    return c;
}

namespace {

// The integral of eval(wi, .) over the sphere, on the chart of the lobe.
stats::IntegrationResult integrate_eval(const PhaseFunction& phase, const Vector3f& wi, const stats::Domain& domain) {
    stats::IntegrationOptions options;
    options.absolute_tolerance = 1e-5;
    options.max_evaluations = 1 << 18;
    options.initial_split = 4;
    stats::AdaptiveIntegration process({0, 0}, {1, 1}, options);
    std::vector<stats::Evaluation> values;
    std::vector<Vector3f> wis, wos;
    std::vector<double> jacobians;
    std::vector<float> evals;
    while (!process.done()) {
        wos.clear();
        jacobians.clear();
        for (const auto& r : process.requests())
            for (int k = 0; k < stats::RulePoints; ++k) {
                const stats::Chart chart = domain.chart(stats::rule_point(r.centre, r.half, k));
                wos.push_back(chart.valid ? Vector3f(chart.point.cast<float>().normalized()) : Vector3f(0, 0, 1));
                jacobians.push_back(chart.valid ? chart.jacobian : 0.0);
            }
        wis.assign(wos.size(), wi);
        evals.assign(wos.size(), 0.0f);
        phase.eval_n(wos.size(), wis.data(), wos.data(), evals.data());
        values.clear();
        for (size_t i = 0; i < wos.size(); ++i) values.push_back({double(evals[i]) * jacobians[i], 0});
        process.feed(values.data(), [&](double) { return options.absolute_tolerance; });
    }
    return process.result();
}

}  // namespace

CheckOutcome check_phase_consistency(const PhaseSetup& setup, const Vector3f& wi, uint64_t samples, uint64_t seed) {
    CheckOutcome out;
    out.samples = samples;
    auto fail = [&](std::string why) {
        if (out.passed) out.reason = std::move(why);
        out.passed = false;
    };
    const PhaseFunction& phase = *setup.phase;
    IndependentSampler sampler(1, seed);
    sampler.start_stream(0);
    std::vector<Vector3f> wis;
    for (uint64_t first = 0; first < samples && out.passed; first += BatchSize) {
        const size_t n = size_t(std::min(BatchSize, samples - first));
        const std::vector<PhaseSample> s = draw(phase, wi, n, sampler, wis);
        std::vector<Vector3f> wos(n);
        for (size_t j = 0; j < n; ++j) wos[j] = s[j].wo.allFinite() ? s[j].wo : Vector3f(0, 0, 1);
        std::vector<float> pdfs(n), evals(n), reversed(n);
        phase.pdf_n(n, wis.data(), wos.data(), pdfs.data());
        phase.eval_n(n, wis.data(), wos.data(), evals.data());
        phase.eval_n(n, wos.data(), wis.data(), reversed.data());
        for (size_t j = 0; j < n && out.passed; ++j) {
            const uint64_t i = first + j;
            if (!(s[j].pdf > 0)) {
                if (s[j].weight != 0) fail(fmt::format("sample {}: weight {} with pdf {}", i, s[j].weight, s[j].pdf));
                continue;
            }
            if (!std::isfinite(s[j].pdf) || !std::isfinite(s[j].weight) || s[j].weight < 0 || !s[j].wo.allFinite()) {
                fail(fmt::format("sample {}: weight {}, pdf {}", i, s[j].weight, s[j].pdf));
                break;
            }
            if (relative_difference(pdfs[j], s[j].pdf) > RelativeTolerance) {
                fail(fmt::format("sample {}: sample() says pdf {:.7g}, pdf() says {:.7g}", i, s[j].pdf, pdfs[j]));
                break;
            }
            if (!std::isfinite(evals[j]) || evals[j] < 0) {
                fail(fmt::format("sample {}: eval {}", i, evals[j]));
                break;
            }
            const double expected = double(evals[j]) / s[j].pdf;
            if (relative_difference(s[j].weight, expected) > RelativeTolerance) {
                fail(fmt::format("sample {}: weight {:.7g} but eval / pdf = {:.7g}", i, s[j].weight, expected));
                break;
            }
            if (relative_difference(evals[j], reversed[j]) > RelativeTolerance) {
                fail(fmt::format("reciprocity: eval(wi, wo) = {:.7g} but eval(wo, wi) = {:.7g}", evals[j], reversed[j]));
                break;
            }
        }
    }
    // The phase function itself is normalised, not only its sampler: chi2
    // compares sampling with pdf() and never reads eval() (Mitsuba issue
    // 134's point), and a wrong constant in eval is consistent with a weight
    // computed from it.
    const Chi2Case c = make_phase_case(setup, wi, seed);
    const stats::IntegrationResult integral = integrate_eval(phase, wi, *c.domain);
    out.statistic = integral.value;
    const double allowed = NormalisationTolerance + (integral.converged ? 0.0 : 3 * integral.error);
    if (!(std::abs(integral.value - 1) <= allowed))
        fail(fmt::format("the integral of eval over the sphere is {:.6g} (+- {:.1g}), not 1", integral.value,
                         integral.error));
    return out;
}

std::optional<MeanCosineResult> test_phase_mean_cosine(const PhaseSetup& setup, const Vector3f& wi, uint64_t samples,
                                                       uint64_t seed, double significance) {
    const std::optional<float> declared = setup.phase->declared_mean_cosine();
    if (!declared) return std::nullopt;
    MeanCosineResult r;
    r.declared = *declared;
    IndependentSampler sampler(1, seed);
    sampler.start_stream(0);
    std::vector<Vector3f> wis;
    stats::OnlineMoments moments;
    uint64_t failed = 0;
    for (uint64_t first = 0; first < samples; first += BatchSize) {
        const size_t n = size_t(std::min(BatchSize, samples - first));
        for (const PhaseSample& s : draw(*setup.phase, wi, n, sampler, wis)) {
            if (!usable(s)) {
                ++failed;
                continue;
            }
            moments.add(double(s.wo.normalized().dot(-wi)));
        }
    }
    r.samples = samples - failed;
    if (r.samples < 2) {
        r.passed = false;
        r.p_value = 0;
        r.reason = fmt::format("{} of {} samples failed", failed, samples);
        return r;
    }
    r.mean = moments.mean();
    r.standard_error = std::sqrt(moments.variance() / double(r.samples));
    const double difference = std::max(0.0, std::abs(r.mean - r.declared) - MeanCosineSlack);
    r.z = difference == 0 ? 0.0 : r.standard_error > 0 ? difference / r.standard_error : INFINITY;
    r.p_value = stats::normal_two_sided(r.z);
    r.passed = r.p_value >= significance;
    if (!r.passed)
        r.reason = fmt::format("mean cosine of the samples {:.5f} +- {:.2g}, declared {:.5g} (z = {:.3g})", r.mean,
                               r.standard_error, r.declared, r.z);
    return r;
}

const std::vector<Vector3f>& phase_stability_directions() {
    static const std::vector<Vector3f> d = [] {
        std::vector<Vector3f> v;
        for (float theta : {0.0f, 1e-4f, 30.0f, 60.0f, 89.99f, 90.0f, 120.0f, 179.99f, 180.0f})
            for (float phi : {0.0f, 77.0f}) v.push_back(incident_direction(theta, phi));
        // Axes with a negative zero and a direction whose frame is built near
        // Duff et al.'s branch (z = -0).
        v.push_back(Vector3f(1.0f, 0.0f, -0.0f));
        v.push_back(Vector3f(0.6f, -0.8f, -0.0f));
        return v;
    }();
    return d;
}

CheckOutcome check_phase_stability(const PhaseSetup& setup, uint64_t samples, uint64_t seed) {
    CheckOutcome out;
    const PhaseFunction& phase = *setup.phase;
    const std::vector<Vector3f>& directions = phase_stability_directions();
    const uint64_t per_direction = std::max<uint64_t>(1, samples / directions.size());
    IndependentSampler sampler(1, seed);
    sampler.start_stream(1);
    uint64_t bad = 0, total = 0;
    auto note = [&](std::string what) {
        if (bad++ == 0) out.reason = std::move(what);
    };
    auto bad_value = [](float v) { return !std::isfinite(v) || v < 0 || v > AbsurdValue; };
    std::vector<Vector3f> wis;
    for (const Vector3f& wi : directions) {
        const std::string at = fmt::format("wi ({:.4g}, {:.4g}, {:.4g})", wi.x(), wi.y(), wi.z());
        for (uint64_t first = 0; first < per_direction; first += BatchSize) {
            const size_t n = size_t(std::min(BatchSize, per_direction - first));
            const std::vector<PhaseSample> s = draw(phase, wi, n, sampler, wis);
            std::vector<Vector3f> wos(n);
            for (size_t j = 0; j < n; ++j) wos[j] = s[j].wo.allFinite() ? s[j].wo : Vector3f(0, 0, 1);
            std::vector<float> pdfs(n), evals(n);
            phase.pdf_n(n, wis.data(), wos.data(), pdfs.data());
            phase.eval_n(n, wis.data(), wos.data(), evals.data());
            for (size_t j = 0; j < n; ++j) {
                ++total;
                if (bad_value(s[j].pdf)) note(fmt::format("{}: sample pdf {}", at, s[j].pdf));
                else if (bad_value(s[j].weight)) note(fmt::format("{}: weight {}", at, s[j].weight));
                else if (s[j].pdf > 0 && !s[j].wo.allFinite()) note(fmt::format("{}: wo is not finite", at));
                else if (s[j].pdf > 0 && !(std::abs(s[j].wo.norm() - 1.0f) <= 1e-3f))
                    note(fmt::format("{}: wo is not a unit vector (length {:.7g})", at, s[j].wo.norm()));
                else if (s[j].pdf > 0 && (bad_value(pdfs[j]) || bad_value(evals[j])))
                    note(fmt::format("{}: pdf() {}, eval() {} of the sampled direction", at, pdfs[j], evals[j]));
            }
        }
        // The peaks: wo = -wi (forward) and wo = wi (backward) exactly.
        for (const Vector3f& wo : {Vector3f(-wi), wi}) {
            ++total;
            const float p = phase.pdf(wi, wo), f = phase.eval(wi, wo);
            if (bad_value(p) || bad_value(f)) note(fmt::format("{}: pdf {} eval {} at wo = {}wi", at, p, f, wo == wi ? "" : "-"));
        }
    }
    out.samples = total;
    out.statistic = double(bad);
    out.passed = bad == 0;
    if (!out.passed) out.reason = fmt::format("{} of {} values bad; first: {}", bad, total, out.reason);
    return out;
}

size_t phase_statistical_tests(const PhaseSetup& setup, const PhaseCheckOptions& options) {
    return options.thetas.size() * (setup.phase->declared_mean_cosine() ? 2 : 1);
}

std::vector<CheckRecord> check_phase(const PhaseSetup& setup, const PhaseCheckOptions& options) {
    const PhaseBudget level = phase_budget(options.quick);
    const uint64_t chi2_samples = options.chi2_samples ? options.chi2_samples : level.chi2_samples;
    const uint64_t consistency_samples = options.consistency_samples ? options.consistency_samples : level.consistency_samples;
    const uint64_t stability_samples = options.stability_samples ? options.stability_samples : level.stability_samples;
    std::vector<CheckRecord> records;
    auto finish = [&](CheckRecord r, double t0) {
        r.seconds = now_seconds() - t0;
        r.plugin = setup.plugin;
        records.push_back(std::move(r));
    };
    for (float theta : options.thetas) {
        const Vector3f wi = incident_direction(theta);
        const std::string where = fmt::format("{} theta={:g}", setup.label(), theta);
        {
            const std::string name = "phase_chi2 " + where;
            const double t0 = now_seconds();
            const uint64_t seed = test_seed(options.seed, name);
            CheckRecord r;
            try {
                r = run_chi2_record(name, make_phase_case(setup, wi, seed), chi2_samples, seed, options.significance);
            } catch (const std::exception& e) {
                r.name = name;
                r.reason = fmt::format("could not run: {}", e.what());
            }
            r.kind = "phase_chi2";
            finish(std::move(r), t0);
        }
        {
            const std::string name = "phase_consistency " + where;
            const double t0 = now_seconds();
            finish(outcome_record(name, "phase_consistency",
                           check_phase_consistency(setup, wi, consistency_samples, test_seed(options.seed, name))),
                   t0);
        }
        const std::string name = "phase_mean_cosine " + where;
        const double t0 = now_seconds();
        if (const auto m = test_phase_mean_cosine(setup, wi, consistency_samples, test_seed(options.seed, name),
                                                  options.significance)) {
            CheckRecord r;
            r.name = name;
            r.kind = "phase_mean_cosine";
            r.passed = m->passed;
            r.p_value = m->p_value;
            r.statistic = m->mean;
            r.samples = m->samples;
            r.reason = m->reason;
            finish(std::move(r), t0);
        }
    }
    const std::string name = "phase_stability " + setup.label();
    const double t0 = now_seconds();
    finish(outcome_record(name, "phase_stability", check_phase_stability(setup, stability_samples, test_seed(options.seed, name))),
           t0);
    return records;
}

}  // namespace wb::checks
