#include "validation/stats/chi2.h"

#include "renderer/core/pcg32.h"
#include "validation/stats/edge_integration.h"
#include "validation/stats/integrate.h"
#include "validation/stats/special_functions.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

namespace wb::stats {
namespace {

constexpr uint64_t ChunkSize = 1 << 16;
constexpr uint64_t SampleBatchSize = 4096;

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU seconds the calling thread has used (the phases' profile in Chi2Result).
double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

std::string format_point(const Vec3& p) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", p.x(), p.y(), p.z()); }

// ---- Sampling ---------------------------------------------------------------

struct ChunkHistogram {
    std::vector<double> counts;
    uint64_t absorbed = 0;
    double sampling_cpu_seconds = 0, binning_cpu_seconds = 0;
    std::optional<std::string> failure;  // first hard failure in this chunk
};

// The hard failures of a sample that was not absorbed, given its cell
// (-1: not in the domain).
std::optional<std::string> classify_sample(const Sample& s, const Domain& domain, uint64_t index, int cell) {
    if (!s.point.allFinite()) return fmt::format("sample {} is NaN/Inf: {}", index, format_point(s.point));
    if (!std::isfinite(s.weight)) return fmt::format("sample {} has a NaN/Inf weight", index);
    if (s.weight < 0) return fmt::format("sample {} has a negative weight {}", index, s.weight);
    if (cell < 0) return fmt::format("sample {} is outside the domain ({}): {}", index, domain.name(), format_point(s.point));
    return std::nullopt;
}

// The size of the engine's call number `call` into the sampler of a chunk:
// anywhere in [1, SampleBatchSize], so that a batched entry point is called
// with every remainder modulo its unrolling (a loop unrolled by four whose
// tail is wrong fails the test), decided by the seed and the call's place
// alone: the same on any number of threads. The variates do not depend on
// it (draw_variates takes them sample after sample).
size_t batch_size(uint64_t seed, uint64_t chunk, uint64_t call) {
    return size_t(SampleBatchSize - hash_combine(hash_combine(seed, chunk), call) % SampleBatchSize);
}

// Counts a batch whose samples are all absorbed or countable (a finite point
// in a cell, a finite weight >= 0), and returns true; else counts nothing
// and returns false (the caller then finds the first failure). The test
// is one pass over the columns before anything is counted.
bool count_batch(const SampleColumns& batch, size_t n, const int* cells, ChunkHistogram& h) {
    const double* x = batch.x.data();
    const double* y = batch.y.data();
    const double* z = batch.z.data();
    const double* weight = batch.weight.data();
    const uint8_t* absorbed = batch.absorbed.data();
    constexpr double Largest = std::numeric_limits<double>::max();
    bool all_countable = true;
    uint64_t absorbed_count = 0;
    for (size_t j = 0; j < n; ++j) {
        // |v| <= Largest is false for inf and NaN. Bitwise & and |: every
        // operand is safe to evaluate, and && and || made GCC branch on each
        // (six unpredictable branches per sample in a batch of NaNs' edge).
        const bool countable = (cells[j] >= 0) & (weight[j] >= 0) & (weight[j] <= Largest) & (std::abs(x[j]) <= Largest) &
                               (std::abs(y[j]) <= Largest) & (std::abs(z[j]) <= Largest);
        all_countable &= (absorbed[j] != 0) | countable;
        absorbed_count += absorbed[j] != 0;
    }
    if (!all_countable) return false;
    h.absorbed += absorbed_count;
    double* counts = h.counts.data();
    for (size_t j = 0; j < n; ++j)
        if (!absorbed[j]) counts[cells[j]] += weight[j];
    return true;
}

// A batch of samples binned: the domain locates all points at once
// (Domain::cells_n, SIMD where it has a kernel), then each sample is checked
// and counted in order, so the first failure reported is the same.
ChunkHistogram sample_chunk(const SampleBatchFunction& sample, const Domain& domain, const Chi2Config& config,
                            uint64_t chunk) {
    ChunkHistogram h;
    h.counts.assign(static_cast<size_t>(config.res_x) * config.res_y, 0.0);
    IndependentSampler sampler(1, config.seed);
    sampler.start_stream(chunk);
    SampleColumns batch(SampleBatchSize);
    std::vector<int> cells(SampleBatchSize);
    const uint64_t begin = chunk * ChunkSize, end = std::min(config.samples, begin + ChunkSize);
    uint64_t call = 0;
    for (uint64_t first = begin, n = 0; first < end; first += n) {
        n = static_cast<size_t>(std::min<uint64_t>(batch_size(config.seed, chunk, call++), end - first));
        const double sampling_start = thread_cpu_seconds();
        sample(sampler, n, batch);
        const double binning_start = thread_cpu_seconds();
        h.sampling_cpu_seconds += binning_start - sampling_start;
        // An absorbed sample's point is not read: its cell is not counted.
        domain.cells_n(n, {batch.x.data(), batch.y.data(), batch.z.data()}, config.res_x, config.res_y, cells.data());
        if (!count_batch(batch, n, cells.data(), h)) {
            for (size_t j = 0; j < n && !h.failure; ++j)
                if (!batch.absorbed[j]) h.failure = classify_sample(batch.get(j), domain, first + j, cells[j]);
            return h;
        }
        h.binning_cpu_seconds += thread_cpu_seconds() - binning_start;
    }
    return h;
}

// ---- Expected counts --------------------------------------------------------

struct CellIntegral {
    IntegrationResult result;
    std::optional<std::string> failure;  // NaN/Inf or negative pdf met while integrating
    bool edge_resolved = false;          // by EdgeResolvingIntegration
    double cpu_seconds = 0;              // of its block, shared out among its cells
};

// The integration of one cell in flight, and the chart of each point it
// asked for: the 2D cubature, or, once that met a discontinuity it did not
// resolve at once (Chi2Config::resolve_edges), the edge-resolving rule.
struct CellProcess {
    AdaptiveIntegration cubature;
    std::optional<EdgeResolvingIntegration> edges;
    std::optional<std::string> failure;
    size_t first_chart = 0, charts = 0;  // its rule points' charts in the block's round
    std::vector<Evaluation> values;
    Eigen::Vector2d lo, hi;  // the cell
    bool may_resolve_edges = false;

    bool done() const { return edges ? edges->done() : cubature.done(); }
    const IntegrationResult& result() const { return edges ? edges->result() : cubature.result(); }
};

Eigen::Vector2d cell_corner(const Chi2Config& config, int cell, int dx, int dy) {
    return {double(cell % config.res_x + dx) / config.res_x, double(cell / config.res_x + dy) / config.res_y};
}

// The pdf's value at a chart point as the integrand of the expected count,
// with the piece of the domain it lies in: outside the chart, and the two
// hemispheres (the densities of BSDFs jump at the horizon; planar points
// all have z = 0), each split where the density is zero.
Evaluation expected_count_density(const Chart& c, double value, double samples, std::optional<std::string>& failure) {
    const int piece = c.point.z() >= 0 ? 1 : 2;
    if (!std::isfinite(value) || value < 0) {
        if (!failure) {
            const std::string what = std::isfinite(value) ? fmt::format("negative ({:.6g})", value) : fmt::format("{}", value);
            failure = fmt::format("pdf is {} at {}", what, format_point(c.point));
        }
        return {0.0, piece};
    }
    return {samples * value * c.jacobian, piece + (value > 0 ? 0 : 2)};
}

// Integrates the cells of a block in lockstep: each round gathers the rule
// points every unfinished cell asks for, evaluates the pdf at all of them in
// one batch, and feeds each cell its values. Every cell refines exactly as
// it would alone, so the result does not depend on the blocks.
void integrate_block(const PdfBatchFunction& pdf, const Domain& domain, const Chi2Config& config,
                     std::vector<CellProcess>& block) {
    const double n = static_cast<double>(config.samples);
    // The cell's sampling noise is sqrt(expected); an error well below it
    // (and below one sample for nearly empty cells) leaves the statistic's
    // distribution unchanged.
    auto tolerance = [&](double expected) { return config.integration_fraction * std::sqrt(std::max(expected, 1.0)); };
    std::vector<Eigen::Vector2d> params;
    std::vector<Chart> charts;
    std::vector<Vec3> points;
    std::vector<double> densities;
    for (;;) {
        params.clear();
        for (CellProcess& p : block) {
            p.first_chart = params.size();
            if (p.edges) {
                if (!p.edges->done())
                    for (const Eigen::Vector2d& q : p.edges->points()) params.push_back(q);
            } else {
                for (const AdaptiveIntegration::Request& r : p.cubature.requests())
                    for (int k = 0; k < RulePoints; ++k) params.push_back(rule_point(r.centre, r.half, k));
            }
            p.charts = params.size() - p.first_chart;
        }
        if (std::all_of(block.begin(), block.end(), [](const CellProcess& p) { return p.done(); })) return;
        // The round's charts at once (SIMD where the domain has a kernel).
        charts.resize(params.size());
        domain.charts_n(params.size(), params.data(), charts.data());
        points.clear();
        for (const Chart& c : charts)
            if (c.valid) points.push_back(c.point);
        densities.assign(points.size(), 0.0);
        if (!points.empty()) pdf(points.size(), points.data(), densities.data());
        size_t next = 0;
        for (CellProcess& p : block) {
            if (p.done()) continue;
            p.values.clear();
            for (size_t k = p.first_chart; k < p.first_chart + p.charts; ++k) {
                const Chart& c = charts[k];
                p.values.push_back(c.valid ? expected_count_density(c, densities[next++], n, p.failure) : Evaluation{0.0, 0});
            }
            if (p.edges) {
                p.edges->feed(p.values.data(), tolerance);
                // A sliver of the light that a cubature point saw and every
                // line missed (a corner poking into the cell between two
                // lines): the cubature, whose state is kept, goes on alone.
                if (p.edges->done() && p.edges->result().value == 0 && p.cubature.result().value > 0) {
                    p.edges.reset();
                    p.may_resolve_edges = false;
                }
                continue;
            }
            p.cubature.feed(p.values.data(), tolerance);
            if (p.may_resolve_edges && !p.cubature.done() && p.cubature.met_discontinuity()) {
                const IntegrationResult& so_far = p.cubature.result();
                p.edges.emplace(p.lo, p.hi, tolerance(so_far.value), config.max_evaluations_per_cell, so_far.evaluations);
            }
        }
    }
}

constexpr size_t CellsPerBlock = 64;

// The integrals of the given cells, each started on an initial_split^2 grid;
// with resolve_edges, a cell whose cubature meets a discontinuity moves to
// the edge-resolving rule.
std::vector<CellIntegral> integrate_cells(const PdfBatchFunction& pdf, const Domain& domain, const Chi2Config& config,
                                          const std::vector<int>& cells, int initial_split, bool resolve_edges) {
    IntegrationOptions options;
    options.max_evaluations = config.max_evaluations_per_cell;
    options.initial_split = initial_split;
    options.cuts_x = domain.jumps_x();
    options.cuts_y = domain.jumps_y();
    std::vector<CellIntegral> out(cells.size());
    const size_t blocks = (cells.size() + CellsPerBlock - 1) / CellsPerBlock;
    tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
        const double cpu_start = thread_cpu_seconds();
        std::vector<CellProcess> block;
        const size_t first = b * CellsPerBlock, last = std::min(cells.size(), first + CellsPerBlock);
        for (size_t i = first; i < last; ++i) {
            const Eigen::Vector2d lo = cell_corner(config, cells[i], 0, 0), hi = cell_corner(config, cells[i], 1, 1);
            block.push_back({AdaptiveIntegration(lo, hi, options), std::nullopt, std::nullopt, 0, 0, {}, lo, hi, resolve_edges});
        }
        integrate_block(pdf, domain, config, block);
        const double cpu_per_cell = (thread_cpu_seconds() - cpu_start) / double(last - first);
        for (size_t i = first; i < last; ++i)
            out[i] = {block[i - first].result(), block[i - first].failure, block[i - first].edges.has_value(), cpu_per_cell};
    });
    return out;
}

// ---- Verdict ----------------------------------------------------------------

bool fail(Chi2Result& r, std::string reason) {
    r.accepted = false;
    r.p_value = 0;
    r.reason = std::move(reason);
    return false;
}

// A correct density integrates to the fraction of samples that were not
// absorbed, up to the sampling error of that fraction and the integration
// error.
std::optional<std::string> check_normalisation(const Chi2Result& r) {
    const double n = static_cast<double>(r.samples);
    const double kept = std::accumulate(r.observed.begin(), r.observed.end(), 0.0) / n;
    const double absorbed = 1 - kept;
    const double sampling_sigma = std::sqrt(std::max(absorbed * (1 - absorbed), 1 / n) / n);
    // 1e-4: float evaluation of a sharp pdf (1 - cos theta near 1e-4) is
    // biased at the 1e-5 level (measured for GGX alpha 0.01).
    const double allowed = 5 * sampling_sigma + r.integral_error + 1e-4;
    if (std::abs(r.integral - kept) <= allowed) return std::nullopt;
    return fmt::format("pdf integrates to {:.6f} but {:.6f} of the samples were not absorbed (allowed difference {:.2g})",
                       r.integral, kept, allowed);
}

}  // namespace

PooledStatistic pooled_chi2_statistic(const std::vector<double>& observed, const std::vector<double>& expected,
                                      double min_expected) {
    std::vector<size_t> order;
    for (size_t i = 0; i < expected.size(); ++i)
        if (expected[i] > 0) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return expected[a] < expected[b]; });

    struct Term {
        double observed = 0, expected = 0;
        int cells = 0;
    };
    std::vector<Term> terms;
    Term pool;
    for (size_t i : order) {
        pool.observed += observed[i];
        pool.expected += expected[i];
        ++pool.cells;
        if (pool.expected >= min_expected) {
            terms.push_back(pool);
            pool = {};
        }
    }
    if (pool.cells > 0) {
        if (terms.empty()) {
            terms.push_back(pool);
        } else {
            terms.back().observed += pool.observed;
            terms.back().expected += pool.expected;
            terms.back().cells += pool.cells;
        }
    }
    PooledStatistic s;
    s.terms = static_cast<int>(terms.size());
    for (const Term& t : terms) {
        s.statistic += sqr(t.observed - t.expected) / t.expected;
        if (t.cells > 1) s.pooled_cells += t.cells;
    }
    return s;
}

void SampleColumns::resize(size_t n) {
    x.resize(n), y.resize(n), z.resize(n), weight.resize(n), absorbed.resize(n), component.resize(n);
}

void SampleColumns::set(size_t i, const Sample& s) {
    x[i] = s.point.x(), y[i] = s.point.y(), z[i] = s.point.z();
    weight[i] = s.weight, absorbed[i] = s.absorbed, component[i] = s.component;
}

Sample SampleColumns::get(size_t i) const { return {Vec3(x[i], y[i], z[i]), weight[i], absorbed[i] != 0, component[i]}; }

SampleBatchFunction batched(SampleFunction sample) {
    return [sample = std::move(sample)](IndependentSampler& sampler, size_t n, SampleColumns& out) {
        for (size_t i = 0; i < n; ++i) out.set(i, sample(sampler));
    };
}

PdfBatchFunction batched(PdfFunction pdf) {
    return [pdf = std::move(pdf)](size_t n, const Vec3* points, double* out) {
        for (size_t i = 0; i < n; ++i) out[i] = pdf(points[i]);
    };
}

CellCounts expected_counts(const PdfBatchFunction& pdf, const Domain& domain, const Chi2Config& config) {
    std::vector<int> all(size_t(config.res_x) * size_t(config.res_y));
    std::iota(all.begin(), all.end(), 0);
    CellCounts out;
    for (const CellIntegral& c : integrate_cells(pdf, domain, config, all, 2, config.resolve_edges)) {
        if (c.failure && !out.failure) out.failure = c.failure;
        out.value.push_back(c.result.value);
        out.error += c.result.error;
        out.converged = out.converged && c.result.converged;
    }
    return out;
}

Chi2Result chi2_test(const SampleFunction& sample, const PdfFunction& pdf, const Domain& domain, const Chi2Config& config) {
    return chi2_test(batched(sample), batched(pdf), domain, config);
}

Chi2Result chi2_test(const SampleBatchFunction& sample, const PdfBatchFunction& pdf, const Domain& domain,
                     const Chi2Config& config) {
    const auto start = std::chrono::steady_clock::now();
    Chi2Result r;
    r.domain = domain.name();
    r.res_x = config.res_x;
    r.res_y = config.res_y;
    r.samples = config.samples;
    const size_t cell_count = static_cast<size_t>(config.res_x) * config.res_y;
    auto finish = [&](Chi2Result& result) {
        result.seconds = seconds_since(start);
        return result;
    };
    if (config.samples == 0 || config.res_x <= 0 || config.res_y <= 0) {
        fail(r, "the test needs at least one sample and one cell");
        return finish(r);
    }

    // Sampling, one histogram per chunk, summed in chunk order.
    const uint64_t chunk_count = (config.samples + ChunkSize - 1) / ChunkSize;
    std::vector<ChunkHistogram> chunks(chunk_count);
    tbb::parallel_for(uint64_t(0), chunk_count, [&](uint64_t k) { chunks[k] = sample_chunk(sample, domain, config, k); });
    r.observed.assign(cell_count, 0.0);
    for (const ChunkHistogram& h : chunks) {
        if (h.failure) {
            fail(r, *h.failure);
            return finish(r);
        }
        for (size_t i = 0; i < cell_count; ++i) r.observed[i] += h.counts[i];
        r.absorbed += h.absorbed;
        r.sampling_cpu_seconds += h.sampling_cpu_seconds;
        r.binning_cpu_seconds += h.binning_cpu_seconds;
    }
    r.observed_absorbed = static_cast<double>(r.absorbed);
    chunks.clear();
    r.sampling_seconds = seconds_since(start);

    // Expected counts. A cell that received samples but integrated to zero
    // is integrated again on a finer initial grid before it is blamed.
    const auto integration_start = std::chrono::steady_clock::now();
    std::vector<int> all(cell_count);
    std::iota(all.begin(), all.end(), 0);
    std::vector<CellIntegral> cells = integrate_cells(pdf, domain, config, all, 2, config.resolve_edges);
    std::vector<int> empty_but_hit;
    for (size_t i = 0; i < cell_count; ++i)
        if (r.observed[i] > 0 && cells[i].result.value == 0) empty_but_hit.push_back(int(i));
    // The finer grid exists to find a sliver of the density between the
    // first pass's points: the cubature keeps every rectangle that saw it,
    // where the lines of the edge rule could pass either side of it.
    const std::vector<CellIntegral> finer = integrate_cells(pdf, domain, config, empty_but_hit, 16, false);
    for (size_t j = 0; j < empty_but_hit.size(); ++j) {
        const double first_pass = cells[empty_but_hit[j]].cpu_seconds;
        cells[empty_but_hit[j]] = finer[j];
        cells[empty_but_hit[j]].cpu_seconds += first_pass;
    }
    r.expected.resize(cell_count);
    const double n = static_cast<double>(config.samples);
    for (size_t i = 0; i < cell_count; ++i) {
        const CellIntegral& c = cells[i];
        if (c.failure) {
            fail(r, *c.failure);
            return finish(r);
        }
        r.expected[i] = c.result.value;
        r.integral += c.result.value / n;
        r.integral_error += c.result.error / n;
        r.pdf_evaluations += c.result.evaluations;
        r.integration_converged = r.integration_converged && c.result.converged;
        r.edge_cells += c.edge_resolved;
        r.integration_cpu_seconds += c.cpu_seconds;
    }
    r.integration_seconds = seconds_since(integration_start);
    r.integrated = true;

    for (size_t i = 0; i < cell_count; ++i)
        if (r.observed[i] > 0 && r.expected[i] <= 0) {
            fail(r, fmt::format("{} samples in cell ({}, {}) whose expected count is zero", r.observed[i],
                                i % config.res_x, i / config.res_x));
            return finish(r);
        }
    if (auto failure = check_normalisation(r)) {
        fail(r, *failure);
        return finish(r);
    }

    // The absorbed samples are one more category of the multinomial.
    r.expected_absorbed = std::max(0.0, n * (1 - r.integral));
    std::vector<double> observed = r.observed, expected = r.expected;
    observed.push_back(r.observed_absorbed);
    expected.push_back(r.expected_absorbed);
    const PooledStatistic s = pooled_chi2_statistic(observed, expected, config.min_expected);
    r.statistic = s.statistic;
    r.dof = s.terms - 1;
    r.pooled_cells = s.pooled_cells;
    r.statistic_computed = true;
    if (r.dof < 1) {
        fail(r, fmt::format("the test has no power: fewer than two cells expect {} samples", config.min_expected));
        return finish(r);
    }
    r.p_value = chi2_survival(r.statistic, r.dof);
    r.accepted = r.p_value >= config.significance;
    if (!r.accepted)
        r.reason = fmt::format("chi2 = {:.1f} with {} dof: p = {:.3g} < {:.3g}", r.statistic, r.dof, r.p_value,
                               config.significance);
    return finish(r);
}

}  // namespace wb::stats
