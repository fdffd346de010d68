#include "renderer/emitters/light_chooser.h"

#include "renderer/core/log.h"

#include <numeric>

namespace wb {

LightChoice parse_light_choice(const std::string& name) {
    if (name == "uniform") return LightChoice::Uniform;
    if (name == "power") return LightChoice::Power;
    throw InputError(fmt::format("unknown light choice '{}': expected uniform or power", name));
}

LightChooser::LightChooser(const std::vector<std::unique_ptr<Emitter>>& emitters, LightChoice rule) {
    std::vector<double> weights;
    for (const auto& e : emitters) {
        emitters_.push_back(e.get());
        weights.push_back(rule == LightChoice::Power ? std::max(0.0, static_cast<double>(e->power())) : 1.0);
    }
    double total = std::accumulate(weights.begin(), weights.end(), 0.0);
    // All emitters dark: nothing to prefer.
    if (!(total > 0.0)) {
        std::fill(weights.begin(), weights.end(), 1.0);
        total = static_cast<double>(weights.size());
    }
    double running = 0.0;
    for (const double w : weights) {
        running += w;
        probabilities_.push_back(static_cast<float>(w / total));
        cdf_.push_back(static_cast<float>(running / total));
    }
    if (!cdf_.empty()) cdf_.back() = 1.0f;
}

LightChooser::Choice LightChooser::choose(float u) const {
    if (emitters_.empty()) return {};
    const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    // upper_bound never lands on a zero-probability entry: its cdf equals
    // its predecessor's, which already exceeds u.
    const std::size_t i = std::min(static_cast<std::size_t>(it - cdf_.begin()), emitters_.size() - 1);
    return {emitters_[i], probabilities_[i]};
}

}  // namespace wb
