#include "validation/checks/batch_checks.h"

#include "renderer/core/sampler.h"
#include "renderer/warps/warps.h"
#include "validation/checks/variates.h"

#include <fmt/format.h>

#include <cmath>
#include <vector>

namespace wb::checks {
namespace {

// Equal up to a few ulps of float, or both tiny.
bool agrees(float a, float b) {
    if (a == b || (std::isnan(a) && std::isnan(b))) return true;
    return std::abs(a - b) <= 1e-5f * std::max(std::abs(a), std::abs(b)) + 1e-30f;
}
bool agrees(const Vector3f& a, const Vector3f& b) { return agrees(a.x(), b.x()) && agrees(a.y(), b.y()) && agrees(a.z(), b.z()); }
bool agrees(const Color3f& a, const Color3f& b) { return agrees(a.x(), b.x()) && agrees(a.y(), b.y()) && agrees(a.z(), b.z()); }

std::string text(const Vector3f& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x(), v.y(), v.z()); }
std::string text(const Color3f& c) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", c.x(), c.y(), c.z()); }
std::string text(float v) { return fmt::format("{:.6g}", v); }

// Records the first disagreement of `what` at query i.
struct Comparison {
    CheckOutcome& out;
    template <typename T>
    void expect(const T& single, const T& batched, const char* what, const std::string& where) {
        if (!out.passed || agrees(single, batched)) return;
        out.passed = false;
        out.reason = fmt::format("{} disagrees with its one-query form at {}: {} (batched) vs {} (one at a time)", what,
                                 where, text(batched), text(single));
    }
};

}  // namespace

CheckOutcome check_bsdf_batches(const BSDF& bsdf, const Vector3f& wi, uint64_t samples, uint64_t seed) {
    CheckOutcome out;
    out.samples = samples;
    Comparison compare{out};
    IndependentSampler sampler(1, seed);
    sampler.start_stream(0);
    const size_t n = samples;
    std::vector<float> u_lobe(n);
    std::vector<Point2f> u(n);
    draw_variates(sampler, n, u_lobe.data(), u.data());
    std::vector<BSDFQuery> batched(n, BSDFQuery(wi));
    std::vector<BSDFSample> batched_samples(n);
    bsdf.sample_n(n, batched.data(), u_lobe.data(), u.data(), batched_samples.data());
    // Queries for eval and pdf: each sampled direction (in its measure), then
    // uniform directions on the sphere.
    std::vector<BSDFQuery> queries;
    for (size_t i = 0; i < n; ++i) {
        BSDFQuery single(wi);
        const BSDFSample s = bsdf.sample(single, u_lobe[i], u[i]);
        const std::string where = fmt::format("sample {} (wi {}, u_lobe {}, u ({}, {}))", i, text(wi), u_lobe[i], u[i].x(), u[i].y());
        compare.expect(s.pdf, batched_samples[i].pdf, "sample_n's pdf", where);
        if (s.pdf > 0) {
            compare.expect(single.wo, batched[i].wo, "sample_n's wo", where);
            compare.expect(s.weight, batched_samples[i].weight, "sample_n's weight", where);
            compare.expect(single.eta, batched[i].eta, "sample_n's eta", where);
            if (single.measure != batched[i].measure && out.passed) {
                out.passed = false;
                out.reason = fmt::format("sample_n's measure disagrees with its one-query form at {}", where);
            }
            queries.push_back(single);
        }
        queries.emplace_back(wi, warp::square_to_uniform_sphere(sampler.next_2d()));
    }
    std::vector<Color3f> values(queries.size());
    std::vector<float> densities(queries.size());
    bsdf.eval_n(queries.size(), queries.data(), values.data());
    bsdf.pdf_n(queries.size(), queries.data(), densities.data());
    for (size_t i = 0; i < queries.size(); ++i) {
        const std::string where = fmt::format("wi {}, wo {}", text(queries[i].wi), text(queries[i].wo));
        compare.expect(bsdf.eval(queries[i]), values[i], "eval_n", where);
        compare.expect(bsdf.pdf(queries[i]), densities[i], "pdf_n", where);
    }
    return out;
}

CheckOutcome check_warp_batches(const PluginWarp& warp, uint64_t samples, uint64_t seed) {
    CheckOutcome out;
    out.samples = samples;
    Comparison compare{out};
    IndependentSampler sampler(1, seed);
    sampler.start_stream(0);
    std::vector<Point2f> u(samples);
    for (Point2f& x : u) x = sampler.next_2d();
    std::vector<Vector3f> points(samples);
    warp.sample_n(samples, u.data(), points.data());
    for (size_t i = 0; i < samples; ++i)
        compare.expect(warp.sample(u[i]), points[i], "sample_n", fmt::format("u ({}, {})", u[i].x(), u[i].y()));
    std::vector<float> densities(samples);
    warp.pdf_n(samples, points.data(), densities.data());
    for (size_t i = 0; i < samples; ++i)
        compare.expect(warp.pdf(points[i]), densities[i], "pdf_n", fmt::format("p {}", text(points[i])));
    return out;
}

}  // namespace wb::checks
