#include "validation/checks/bsdf_checks.h"

#include "renderer/bsdfs/catalog.h"
#include "renderer/bsdfs/factory.h"
#include "renderer/bsdfs/ior.h"
#include "validation/checks/lobe_domain.h"
#include "validation/checks/variates.h"
#include "validation/stats/ttest.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>

namespace wb::checks {
namespace {

using stats::Vec3;

// sample() and eval()/pdf() compute the same quantities by different
// formulas in float; they must agree to 1e-4 relative, plus 1e-5 / |cos|
// for each grazing direction, where float cancellation in the half vector
// and the Fresnel term grows like 1 / cos theta (measured: 2e-4 at 89 deg).
double consistency_tolerance(const Vector3f& wi, const Vector3f& wo) {
    auto grazing = [](float c) { return 1e-5 / std::max(std::abs(double(c)), 1e-6); };
    return 1e-4 + grazing(wi.z()) + grazing(wo.z());
}
constexpr double AbsurdWeight = 1e6;

double relative_difference(double a, double b) {
    const double scale = std::max({std::abs(a), std::abs(b), 1e-30});
    return std::abs(a - b) / scale;
}

bool is_transmission(const Vector3f& wi, const Vector3f& wo) { return wi.z() * wo.z() < 0; }

// IOR on the side of direction v (+z is outside).
float ior_of_side(const BsdfSetup& s, const Vector3f& v) { return v.z() >= 0 ? s.ext_ior : s.int_ior; }

// Consistency and stability query in batches of this many samples: one
// sample_n, pdf_n and eval_n call per batch (a BSDF written in Python gets
// arrays, not one call per sample).
constexpr uint64_t CheckBatchSize = 4096;

// n samples at wi with the variates in the order of variates.h, and pdf() and eval()
// of every sampled query that `evaluate` selects (zero for the others);
// with `swapped`, eval() of (wo, wi) too for the selected solid-angle ones.
struct DrawnBatch {
    std::vector<BSDFQuery> recs;
    std::vector<BSDFSample> samples;
    std::vector<float> pdfs;
    std::vector<Color3f> evals, swapped_evals;
};

template <typename Select>
DrawnBatch draw_batch(const BSDF& bsdf, const Vector3f& wi, size_t n, IndependentSampler& sampler, Select evaluate,
                      bool swapped) {
    DrawnBatch b;
    std::vector<float> u_lobe(n);
    std::vector<Point2f> u(n);
    draw_variates(sampler, n, u_lobe.data(), u.data());
    b.recs.assign(n, BSDFQuery(wi));
    b.samples.resize(n);
    bsdf.sample_n(n, b.recs.data(), u_lobe.data(), u.data(), b.samples.data());
    std::vector<size_t> selected, solid;
    std::vector<BSDFQuery> queries, reversed;
    for (size_t i = 0; i < n; ++i) {
        if (!evaluate(b.recs[i], b.samples[i])) continue;
        selected.push_back(i);
        queries.push_back(b.recs[i]);
        if (swapped && b.recs[i].measure == Measure::SolidAngle) {
            solid.push_back(i);
            reversed.emplace_back(b.recs[i].wo, wi);
        }
    }
    std::vector<float> pdfs(selected.size());
    std::vector<Color3f> evals(selected.size()), reversed_evals(solid.size());
    bsdf.pdf_n(queries.size(), queries.data(), pdfs.data());
    bsdf.eval_n(queries.size(), queries.data(), evals.data());
    bsdf.eval_n(reversed.size(), reversed.data(), reversed_evals.data());
    b.pdfs.assign(n, 0.0f);
    b.evals.assign(n, Color3f::Zero());
    b.swapped_evals.assign(n, Color3f::Zero());
    for (size_t k = 0; k < selected.size(); ++k) {
        b.pdfs[selected[k]] = pdfs[k];
        b.evals[selected[k]] = evals[k];
    }
    for (size_t k = 0; k < solid.size(); ++k) b.swapped_evals[solid[k]] = reversed_evals[k];
    return b;
}

// Mirror direction of wi about the normal, and the refracted one (Snell's
// law, local frame), if any.
Vector3f reflected(const Vector3f& wi) { return {-wi.x(), -wi.y(), wi.z()}; }
std::optional<Vector3f> refracted(const Vector3f& wi, float eta) {
    const float cos2_t = 1 - (1 - wi.z() * wi.z()) / (eta * eta);
    if (cos2_t <= 0) return std::nullopt;
    return Vector3f(-wi.x() / eta, -wi.y() / eta, -std::copysign(std::sqrt(cos2_t), wi.z()));
}

}  // namespace

double refraction_lobe_width(const BsdfSetup& s) {
    if (!s.bsdf->has_transmission()) return s.alpha;
    // Snell at a microfacet tilted by alpha deviates the refracted ray by
    // about alpha |1 - 1/eta| from the straight-through direction.
    const double eta = double(s.int_ior) / s.ext_ior;
    return s.alpha * std::abs(1 - 1 / eta);
}

std::string BsdfSetup::label() const {
    std::string s = type;
    for (const auto& [k, v] : params) s += fmt::format(" {}={}", k, v);
    return s;
}

float lobe_roughness(const Properties& props) {
    float alpha = 1;
    bool any = false;
    for (const char* name : {"alpha", "alpha_u", "alpha_v"})
        if (props.has(name)) {
            const float a = props.get_float(name);
            alpha = any ? std::min(alpha, a) : a;
            any = true;
        }
    return alpha;
}

BsdfSetup make_bsdf_setup(const std::string& type, const std::vector<std::pair<std::string, std::string>>& params) {
    BsdfSetup s;
    s.type = type;
    s.params = params;
    const SceneNode node = make_bsdf_node(type, params);
    s.bsdf = create_bsdf(node);
    // A parameter given here that the BSDF never read is a typo (`beta` for
    // `alpha`): the configuration named would never have been tested.
    const std::vector<std::string> unread = node.props.unqueried();
    for (const auto& [key, value] : params)
        if (std::find(unread.begin(), unread.end(), key) != unread.end()) {
            std::vector<std::string> known;
            for (const BSDFParam& p : find_bsdf_entry(type)->defaults) known.push_back(p.name);
            throw InputError(fmt::format("bsdf '{}' has no parameter '{}': its parameters are {}", type, key,
                                         known.empty() ? "none" : fmt::format("{}", fmt::join(known, ", "))));
        }
    const Properties& p = node.children.empty() ? node.props : node.children.front()->props;
    // The narrowest lobe sizes the chi2 grid: the smaller of an anisotropic pair.
    s.alpha = lobe_roughness(p);
    if (p.has("int_ior")) s.int_ior = read_ior(p, "int_ior", 1.5f);
    if (p.has("ext_ior")) s.ext_ior = read_ior(p, "ext_ior", 1.0f);
    return s;
}

std::vector<float> chi2_thetas(bool transmissive) {
    std::vector<float> thetas = {0, 60, 89};
    if (transmissive) thetas.insert(thetas.end(), {120, 179});
    return thetas;
}

std::vector<float> stability_thetas(bool transmissive) {
    std::vector<float> thetas = {0, 30, 60, 80, 85, 89, 89.9f};
    if (transmissive)
        for (float t : std::vector<float>(thetas)) thetas.push_back(180 - t);
    thetas.push_back(90);
    if (!transmissive) thetas.push_back(100);
    return thetas;
}

Vector3f incident_direction(float theta_deg, float phi_deg) {
    // Exactly on the normal and on the horizon, not what cos/sin round to.
    if (theta_deg == 0) return {0, 0, 1};
    if (theta_deg == 180) return {0, 0, -1};
    Vector3f wi = spherical_direction(deg_to_rad(theta_deg), deg_to_rad(phi_deg));
    if (theta_deg == 90) wi.z() = 0;
    return wi.normalized();
}

Chi2Case make_bsdf_case(const BsdfSetup& setup, const Vector3f& wi, uint64_t seed) {
    Chi2Case c;
    c.name = fmt::format("bsdf {} theta={:.4g}", setup.label(), rad_to_deg(safe_acos(wi.z())));
    std::shared_ptr<const BSDF> bsdf = setup.bsdf;
    // Batched through BSDF::sample_directions_n / pdf_n, the variates in the order of variates.h.
    c.sample = [bsdf, wi](IndependentSampler& s, size_t n, stats::SampleColumns& out) {
        thread_local std::vector<float> u_lobe, u_x, u_y, x, y, z;
        thread_local std::vector<uint8_t> sampled;
        thread_local std::vector<Lobe> lobe;
        for (auto* column : {&u_lobe, &u_x, &u_y, &x, &y, &z}) column->resize(n);
        sampled.resize(n);
        lobe.resize(n);
        draw_variates(s, n, u_lobe.data(), u_x.data(), u_y.data());
        bsdf->sample_directions_n(wi, n, {u_lobe.data(), u_x.data(), u_y.data()},
                                  {x.data(), y.data(), z.data(), sampled.data(), lobe.data()});
        out.set_points(n, x.data(), y.data(), z.data(), sampled.data(), lobe.data());
    };
    c.pdf = [bsdf, wi](size_t n, const Vec3* d, double* out) {
        std::vector<BSDFQuery> recs;
        recs.reserve(n);
        for (size_t i = 0; i < n; ++i) recs.emplace_back(wi, d[i].cast<float>().normalized());
        std::vector<float> values(n);
        bsdf->pdf_n(n, recs.data(), values.data());
        std::copy(values.begin(), values.end(), out);
    };
    c.domain = stats::make_sphere_domain();
    set_resolution(c, 20);
    if (std::min(double(setup.alpha), refraction_lobe_width(setup)) < SharpLobeAlpha) {
        // Reflection lobe in wi's hemisphere; refraction lobe (if any) in the other.
        const Vector3f r = reflected(wi);
        const float eta = wi.z() >= 0 ? setup.int_ior / setup.ext_ior : setup.ext_ior / setup.int_ior;
        const auto t = setup.bsdf->has_transmission() ? refracted(wi, eta) : std::nullopt;
        const Vector3f other = t ? *t : Vector3f(r.x(), r.y(), -r.z());
        const Vector3f upper = r.z() >= 0 ? r : other, lower = r.z() >= 0 ? other : r;
        c.domain = make_lobe_domain(c.sample, upper.cast<double>(), lower.cast<double>(), seed);
        set_resolution(c, 40);
    }
    return c;
}

CheckOutcome check_consistency(const BsdfSetup& setup, const Vector3f& wi, uint64_t samples, uint64_t seed) {
    CheckOutcome out;
    out.samples = samples;
    auto fail = [&](std::string why) {
        if (out.passed) out.reason = std::move(why);
        out.passed = false;
    };
    const BSDF& bsdf = *setup.bsdf;
    IndependentSampler sampler(1, seed);
    sampler.start_stream(0);
    std::array<stats::OnlineMoments, 3> albedo;
    double worst = 0;
    // What sample() says is checked against pdf() and eval() where it produced something valid.
    auto evaluate = [](const BSDFQuery&, const BSDFSample& s) {
        return s.pdf > 0 && s.weight.allFinite() && !(s.weight < 0).any();
    };
    for (uint64_t first = 0; first < samples && out.passed; first += CheckBatchSize) {
        const size_t count = size_t(std::min(CheckBatchSize, samples - first));
        const DrawnBatch batch = draw_batch(bsdf, wi, count, sampler, evaluate, true);
        for (size_t j = 0; j < count && out.passed; ++j) {
            const uint64_t i = first + j;
            const BSDFQuery& rec = batch.recs[j];
            const BSDFSample& s = batch.samples[j];
            if (!(s.pdf > 0)) {
                if (!(s.weight == 0).all()) fail(fmt::format("sample {}: weight {} with pdf {}", i, s.weight.maxCoeff(), s.pdf));
                for (auto& a : albedo) a.add(0);
                continue;
            }
            if (!s.weight.allFinite() || (s.weight < 0).any()) {
                fail(fmt::format("sample {}: weight ({}, {}, {})", i, s.weight.x(), s.weight.y(), s.weight.z()));
                break;
            }
            // Undo the radiance scaling 1 / eta^2 of refraction for the furnace.
            const float unscale = is_transmission(wi, rec.wo) ? sqr(rec.eta) : 1.0f;
            for (int ch = 0; ch < 3; ++ch) albedo[ch].add(double(s.weight[ch]) * unscale);
            const float pdf = batch.pdfs[j];
            const double pdf_error = relative_difference(pdf, s.pdf);
            worst = std::max(worst, pdf_error);
            const double tolerance = consistency_tolerance(wi, rec.wo);
            if (pdf_error > tolerance) {
                fail(fmt::format("sample {}: sample() says pdf {:.7g}, pdf() says {:.7g}", i, s.pdf, pdf));
                break;
            }
            const Color3f f = batch.evals[j];
            if (!f.allFinite() || (f < 0).any()) {
                fail(fmt::format("sample {}: eval ({}, {}, {})", i, f.x(), f.y(), f.z()));
                break;
            }
            // Delta lobes follow pbrt's convention f = F / |cos theta_o| (times
            // the Dirac delta), so the same identity holds for them.
            const float cosine = std::abs(rec.wo.z());
            for (int ch = 0; ch < 3; ++ch) {
                const double expected = double(f[ch]) * cosine / s.pdf;
                const double e = relative_difference(s.weight[ch], expected);
                worst = std::max(worst, e);
                if (e > tolerance) {
                    fail(fmt::format("sample {}: weight {:.7g} but eval*|cos|/pdf = {:.7g}", i, s.weight[ch], expected));
                    break;
                }
            }
            if (!out.passed) break;
            // Reciprocity at the sampled pair: f(wi, wo) = f(wo, wi) for
            // reflection; f(wi, wo) / eta_i^2 = f(wo, wi) / eta_o^2 for
            // refraction with radiance scaling.
            if (rec.measure == Measure::SolidAngle) {
                const Color3f g = batch.swapped_evals[j];
                const double scale = is_transmission(wi, rec.wo) ? sqr(ior_of_side(setup, rec.wo) / ior_of_side(setup, wi)) : 1.0;
                const double lhs = f.maxCoeff(), rhs = g.maxCoeff() / scale;
                // Looser than the weight identity: the two evaluations compute h
                // and F from different float inputs. Since the half vector and
                // 1 - F are computed without cancellation (renderer/bsdfs/
                // half_vector.h, fresnel.h) the worst measured difference is 3.3e-4
                // (rough dielectrics, 50 000 samples per alpha x theta, 89 deg
                // included); the grazing allowance and the absolute comparison in
                // weight units (f |cos theta_o| / pdf, floor 1e-3) are margins
                // kept from before that fix (when 1 - F was 20 % off at the
                // critical angle), not needed by any correct BSDF.
                auto grazing = [](float c) { return 2e-4 / std::max(std::abs(double(c)), 1e-6); };
                const double reciprocity_tolerance = 1e-3 + grazing(wi.z()) + grazing(rec.wo.z());
                const double to_weight = std::abs(rec.wo.z()) / s.pdf;
                if (relative_difference(lhs, rhs) > reciprocity_tolerance && std::abs(lhs - rhs) * to_weight > 1e-3) {
                    fail(fmt::format("reciprocity: f(wi, wo) = {:.7g} but f(wo, wi) scaled = {:.7g}", lhs, rhs));
                    break;
                }
            }
        }
    }
    out.statistic = worst;
    if (!out.passed) return out;
    // White furnace: the albedo (mean weight) must not exceed 1 beyond its
    // sampling error; delta BSDFs conserve energy exactly.
    for (int ch = 0; ch < 3; ++ch) {
        const double mean = albedo[ch].mean(), se = std::sqrt(albedo[ch].variance() / double(samples));
        if (mean > 1 + 4 * se + 1e-3) fail(fmt::format("white furnace: albedo {:.5f} > 1 (+- {:.1g})", mean, se));
    }
    return out;
}

CheckOutcome check_stability(const BsdfSetup& setup, const Vector3f& wi, uint64_t samples, uint64_t seed) {
    CheckOutcome out;
    out.samples = samples;
    const BSDF& bsdf = *setup.bsdf;
    IndependentSampler sampler(1, seed);
    sampler.start_stream(1);
    // A density may legitimately reach ~1 / (pi w^2) for a lobe of angular
    // width w: alpha for reflection, alpha |1 - 1/eta| for refraction.
    const double width = std::min(double(setup.alpha), refraction_lobe_width(setup));
    const double absurd_pdf = AbsurdWeight * std::max(1.0, 1.0 / (width * width));
    uint64_t bad = 0;
    auto bad_value = [](float v, double limit) { return !std::isfinite(v) || v < 0 || v > limit; };
    auto evaluate = [](const BSDFQuery& rec, const BSDFSample& s) {
        return s.pdf > 0 && rec.measure == Measure::SolidAngle && rec.wo.allFinite();
    };
    for (uint64_t first = 0; first < samples; first += CheckBatchSize) {
        const size_t count = size_t(std::min(CheckBatchSize, samples - first));
        const DrawnBatch batch = draw_batch(bsdf, wi, count, sampler, evaluate, false);
        for (size_t j = 0; j < count; ++j) {
            const uint64_t i = first + j;
            const BSDFQuery& rec = batch.recs[j];
            const BSDFSample& s = batch.samples[j];
            std::string what;
            if (bad_value(s.pdf, absurd_pdf)) what = fmt::format("pdf {}", s.pdf);
            else if (bad_value(s.weight.maxCoeff(), AbsurdWeight) || bad_value(s.weight.minCoeff(), AbsurdWeight))
                what = fmt::format("weight ({}, {}, {})", s.weight.x(), s.weight.y(), s.weight.z());
            else if (s.pdf > 0 && !rec.wo.allFinite()) what = "wo is not finite";
            else if (s.pdf > 0 && !(std::abs(rec.wo.norm() - 1.0f) <= 1e-3f))
                what = fmt::format("wo is not a unit vector (length {})", rec.wo.norm());
            else if (s.pdf > 0 && rec.measure == Measure::SolidAngle) {
                const float p = batch.pdfs[j];
                const Color3f f = batch.evals[j];
                if (bad_value(p, absurd_pdf)) what = fmt::format("pdf() {}", p);
                else if (!f.allFinite() || (f < 0).any()) what = fmt::format("eval ({}, {}, {})", f.x(), f.y(), f.z());
            }
            if (!what.empty()) {
                if (bad == 0) out.reason = fmt::format("sample {}: {}", i, what);
                ++bad;
            }
        }
    }
    out.statistic = double(bad);
    out.passed = bad == 0;
    if (!out.passed) out.reason = fmt::format("{} of {} samples bad; first: {}", bad, samples, out.reason);
    return out;
}

}  // namespace wb::checks
