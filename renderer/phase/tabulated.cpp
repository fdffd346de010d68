#include "renderer/phase/tabulated.h"

#include "renderer/phase/phase_formulas.h"
#include "renderer/core/one_lane.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace wb {

namespace pf = phase::formula;

std::vector<float> TabulatedPhase::parse_values(const std::string& text) {
    std::vector<float> values;
    size_t i = 0;
    while (i < text.size()) {
        if (text[i] == ',' || std::isspace(static_cast<unsigned char>(text[i]))) {
            ++i;
            continue;
        }
        size_t end = i;
        while (end < text.size() && text[end] != ',' && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
        float v = 0;
        const auto [ptr, ec] = std::from_chars(text.data() + i, text.data() + end, v);
        if (ec != std::errc() || ptr != text.data() + end || !std::isfinite(v) || v < 0)
            throw InputError(fmt::format("tabphase values: '{}' is not a finite non-negative number",
                                         text.substr(i, end - i)));
        values.push_back(v);
        i = end;
    }
    if (values.size() < 2) throw InputError(fmt::format("tabphase values '{}': expected at least two numbers", text));
    if (*std::max_element(values.begin(), values.end()) <= 0)
        throw InputError(fmt::format("tabphase values '{}': all zero", text));
    return values;
}

TabulatedPhase::TabulatedPhase(const SceneNode& node) : TabulatedPhase([&] {
    try {
        return parse_values(node.props.get_string("values", "1, 0.4, 0.3, 0.6, 2, 6"));
    } catch (const InputError& e) {
        node.props.fail("values", e.what());
    }
}()) {}

TabulatedPhase::TabulatedPhase(std::vector<float> values) : values_(std::move(values)) {
    // Trapezoids of width h: the integral of the interpolant over [-1, 1].
    const double h = 2.0 / double(values_.size() - 1);
    double total = 0;
    for (size_t k = 0; k + 1 < values_.size(); ++k) total += 0.5 * h * (double(values_[k]) + values_[k + 1]);
    density_.resize(values_.size());
    for (size_t k = 0; k < values_.size(); ++k) density_[k] = float(values_[k] / total);
    cdf_.assign(values_.size(), 0.0f);
    double below = 0, mean = 0;
    for (size_t k = 0; k + 1 < values_.size(); ++k) {
        const double a = density_[k], b = density_[k + 1], mu0 = -1 + double(k) * h;
        // E[mu] over the segment: h * integral_0^1 (mu0 + h t)(a + (b - a) t) dt.
        mean += h * (mu0 * (a + b) / 2 + h * (a / 2 + (b - a) / 3));
        below += 0.5 * h * (a + b);
        cdf_[k + 1] = float(below);
    }
    mean_cosine_ = float(mean);
}

float TabulatedPhase::mu_density(float mu) const {
    const float x = std::clamp((mu + 1.0f) / segment_width(), 0.0f, float(values_.size() - 1));
    const size_t k = std::min(size_t(x), values_.size() - 2);
    const float t = x - float(k);
    return (1.0f - t) * density_[k] + t * density_[k + 1];
}

float TabulatedPhase::eval(const Vector3f& wi, const Vector3f& wo) const { return pdf(wi, wo); }

float TabulatedPhase::pdf(const Vector3f& wi, const Vector3f& wo) const {
    const pf::Cosine<float> c = pf::cosine_between(simd::one_lane(wi), simd::one_lane(wo));
    // Uniform in phi: the density in solid angle is that of mu over 2 pi.
    return mu_density(0.5f * (c.one_plus_mu - c.one_minus_mu)) * Inv2Pi;
}

PhaseSample TabulatedPhase::sample_from(const std::vector<float>& density, const std::vector<float>& cdf,
                                        const Vector3f& wi, const Point2f& u) const {
    // The segment k with cdf[k] <= u < cdf[k + 1] (the last for u beyond it).
    const size_t segments = values_.size() - 1;
    const size_t k = std::min(size_t(std::upper_bound(cdf.begin(), cdf.end(), u.x()) - cdf.begin()), segments) - 1;
    const float h = segment_width();
    const float t =
        std::clamp(pf::linear_segment_fraction(density[k], density[k + 1], (u.x() - cdf[k]) / h), 0.0f, 1.0f);
    // 1 + mu and 1 - mu from the segment's index, exactly at the table's points.
    const pf::Cosine<float> c{h * (float(segments - k) - t), h * (float(k) + t)};
    const float p = ((1.0f - t) * density[k] + t * density[k + 1]) * Inv2Pi;
    // Mitsuba's azimuth, mirrored (tabulated.h).
    return {simd::eigen_vector(pf::scattered_direction(simd::one_lane(wi), c, u.y(), true)), 1.0f, p};
}

PhaseSample TabulatedPhase::sample(const Vector3f& wi, const Point2f& u) const {
    PhaseSample s = sample_from(density_, cdf_, wi, u);
    // pdf() of the direction, so that sample and pdf agree to the bit on the
    // density's kinks.
    s.pdf = pdf(wi, s.wo);
    return s;
}

std::string TabulatedPhase::to_string() const { return fmt::format("tabphase({} values)", values_.size()); }

}  // namespace wb
