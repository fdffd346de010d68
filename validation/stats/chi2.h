// Pearson's chi-square goodness-of-fit test of a sampling routine against
// its claimed density.
//
// N samples are drawn and binned on a grid over a Domain; the expected count
// of each cell is N times the integral of pdf * |J| over it (adaptive
// cubature, tolerance tied to the expected count); cells with small expected
// counts are pooled; the p-value is the chi-square upper tail. Before any
// statistic, hard failures are reported with their reason: a sample outside
// the domain, NaN/Inf samples or densities, negative densities, samples in
// cells whose expected count is zero, and a density whose integral differs
// from the fraction of samples that were not absorbed.
//
// Same seed => same result whatever the number of threads: sample chunk k
// always uses the sampler stream k and chunk histograms are summed in order.
#pragma once

#include "renderer/core/sampler.h"
#include "validation/stats/domain.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace wb::stats {

// One draw of the routine under test: a point of the domain with its weight,
// or `absorbed` when the routine produced nothing (a BSDF sample below the
// horizon, say).
struct Sample {
    Vec3 point = Vec3::Zero();
    double weight = 1;
    bool absorbed = false;
    // Which component of a mixture drew the sample (a BSDF's lobe), 0 when
    // the routine has one. Only the lobe domain's pilot run reads it.
    int component = 0;

    static Sample absorbed_sample() { return {Vec3::Zero(), 0, true}; }
};

// A batch of samples as the engine bins them: columns, so that a domain
// reads the points with contiguous SIMD loads (docs/performance.md).
struct SampleColumns {
    std::vector<double> x, y, z, weight;
    std::vector<uint8_t> absorbed;
    std::vector<int> component;

    explicit SampleColumns(size_t n = 0) { resize(n); }
    void resize(size_t n);
    size_t size() const { return x.size(); }
    void set(size_t i, const Sample& s);
    // A point of weight 1 drawn by `component`.
    void set_point(size_t i, double px, double py, double pz, int by_component = 0) {
        x[i] = px, y[i] = py, z[i] = pz, weight[i] = 1, absorbed[i] = false, component[i] = by_component;
    }
    void set_absorbed(size_t i) { set(i, Sample::absorbed_sample()); }
    Sample get(size_t i) const;
    // Samples [0, n) from float columns: the point (x, y, z) of weight 1 drawn
    // by component[i] where sampled[i], else absorbed (whose point and weight
    // nothing reads). One plain loop per column, so that each runs in SIMD lanes.
    template <class Component>
    void set_points(size_t n, const float* px, const float* py, const float* pz, const uint8_t* sampled,
                    const Component* by_component) {
        set_points_and_absorbed(n, px, py, pz, sampled);
        int* c = component.data();
        for (size_t i = 0; i < n; ++i) c[i] = int(by_component[i]) * int(sampled[i] != 0);
    }
    // The same, every point drawn by component 0.
    void set_points(size_t n, const float* px, const float* py, const float* pz, const uint8_t* sampled) {
        set_points_and_absorbed(n, px, py, pz, sampled);
        std::fill_n(component.data(), n, 0);
    }

private:
    void set_points_and_absorbed(size_t n, const float* px, const float* py, const float* pz, const uint8_t* sampled) {
        convert(n, px, x.data()), convert(n, py, y.data()), convert(n, pz, z.data());
        std::fill_n(weight.data(), n, 1.0);
        uint8_t* a = absorbed.data();
        for (size_t i = 0; i < n; ++i) a[i] = sampled[i] == 0;
    }
    static void convert(size_t n, const float* from, double* to) {
        for (size_t i = 0; i < n; ++i) to[i] = from[i];
    }
};

// Draws one sample, taking its variates from the sampler (so that a BSDF may
// take a lobe variate and a 2D variate, a warp just a 2D variate).
using SampleFunction = std::function<Sample(IndependentSampler&)>;
// The claimed density at a point of the domain (area or solid angle).
using PdfFunction = std::function<double(const Vec3&)>;

// The batched forms the engine calls: n samples at once (taking their
// variates from the sampler in the order n calls of a SampleFunction would),
// and the density at n points. Code that is faster on arrays (a plugin's
// batched entry points, a numpy callback) gives these; the engine's batches
// are large (up to 4096 samples, of sizes varied with the seed, and the
// cubature points of many cells). A batch writes samples [0, n) of `out`,
// whose size is at least n.
using SampleBatchFunction = std::function<void(IndependentSampler& sampler, size_t n, SampleColumns& out)>;
using PdfBatchFunction = std::function<void(size_t n, const Vec3* points, double* out)>;

// One call per sample or point, batched.
SampleBatchFunction batched(SampleFunction sample);
PdfBatchFunction batched(PdfFunction pdf);

struct Chi2Config {
    uint64_t samples = 1'000'000;
    int res_x = 40, res_y = 20;
    uint64_t seed = 0;
    // Cells expecting fewer samples are pooled (Nori's minExpFrequency).
    double min_expected = 5;
    // Reject when p < significance (pass the Sidak-corrected value for a run).
    double significance = 0.01;
    // Admissible integration error of a cell, as a fraction of the sampling
    // noise sqrt(max(expected, 1)) of its count.
    double integration_fraction = 0.01;
    uint64_t max_evaluations_per_cell = 1 << 18;
    // A cell whose cubature meets a discontinuity of the pdf (a light's
    // outline, beyond which the density is zero) and has not converged is
    // integrated again by EdgeResolvingIntegration (edge_integration.h),
    // which locates the discontinuity on each line of the cell instead of
    // halving rectangles along it: its cost grows with log(1 / tolerance),
    // not 1 / tolerance, at the same tolerance. Emitters set it (Chi2Case).
    bool resolve_edges = false;
};

struct Chi2Result {
    // What the test got to before a hard failure stopped it: the pdf's
    // integral (expected counts) and the statistic (statistic, dof, p).
    bool integrated = false, statistic_computed = false;
    double statistic = 0;
    int dof = 0;
    int pooled_cells = 0;  // cells merged into pools of expected >= min_expected
    double p_value = 0;
    bool accepted = false;
    std::string reason;  // why it failed; empty when accepted
    std::string domain;

    int res_x = 0, res_y = 0;
    // Row-major (res_y rows of res_x cells), in counts.
    std::vector<double> observed, expected;
    double observed_absorbed = 0, expected_absorbed = 0;

    // Integral of the pdf over the domain and its estimated error.
    double integral = 0, integral_error = 0;
    bool integration_converged = true;
    uint64_t pdf_evaluations = 0;
    uint64_t samples = 0;
    uint64_t absorbed = 0;
    double seconds = 0, sampling_seconds = 0, integration_seconds = 0;
    // CPU seconds summed over threads (each thread's own CPU clock, so they
    // do not grow with the machine's load as the wall times do): drawing the
    // samples, locating and counting them (both within sampling_seconds),
    // and integrating the cells.
    double sampling_cpu_seconds = 0, binning_cpu_seconds = 0, integration_cpu_seconds = 0;
    // Cells integrated by EdgeResolvingIntegration (Chi2Config::resolve_edges).
    int edge_cells = 0;
};

Chi2Result chi2_test(const SampleBatchFunction& sample, const PdfBatchFunction& pdf, const Domain& domain,
                     const Chi2Config& config);
// The same test of a routine given one sample or point at a time.
Chi2Result chi2_test(const SampleFunction& sample, const PdfFunction& pdf, const Domain& domain, const Chi2Config& config);

// N (config.samples) times the integral of pdf * |J| over each cell of the
// config's grid, row-major: chi2_test's expected counts on their own (with
// the edge-resolving rule under config.resolve_edges), for tests whose
// observed counts are not a histogram of the domain (the light choice's
// shares). `failure`: the first NaN, infinite or negative density met.
struct CellCounts {
    std::vector<double> value;
    double error = 0;  // summed over the cells
    bool converged = true;
    std::optional<std::string> failure;
};
CellCounts expected_counts(const PdfBatchFunction& pdf, const Domain& domain, const Chi2Config& config);

// The pooling step on its own: cells sorted by expected count and merged
// consecutively until each pool expects at least min_expected samples; a
// remainder joins the last pool. Cells with zero expectation are skipped.
struct PooledStatistic {
    double statistic = 0;
    int terms = 0;
    int pooled_cells = 0;
};
PooledStatistic pooled_chi2_statistic(const std::vector<double>& observed, const std::vector<double>& expected,
                                      double min_expected);

}  // namespace wb::stats
