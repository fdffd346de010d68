// Reconstruction filters: how much a sample at offset (dx, dy) pixels from a
// pixel centre contributes to that pixel. Separable: w(dx, dy) = f(dx) f(dy).
#pragma once

#include "renderer/scene/scene_node.h"

#include <memory>

namespace wb {

class ReconstructionFilter {
public:
    virtual ~ReconstructionFilter() = default;
    // Support of f: it is zero outside [-radius, radius].
    virtual float radius() const = 0;
    // The 1D profile f(x); need not be normalised (the film divides by the sum of weights).
    virtual float eval(float x) const = 0;
    virtual std::string to_string() const = 0;
};

// box (radius 0.5), tent (radius 1), gaussian (stddev 0.5, radius 2: the
// default of Nori and Mitsuba), mitchell (B = C = 1/3, radius 2).
std::unique_ptr<ReconstructionFilter> create_filter(const SceneNode& node);
std::unique_ptr<ReconstructionFilter> create_default_filter();

}  // namespace wb
