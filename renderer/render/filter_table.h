// A reconstruction filter's 1D profile tabulated over [0, radius] and read
// with linear interpolation. Splatting evaluates the profile at every pixel
// a sample reaches (16 to 25 per sample for the default Gaussian), and the
// Gaussian's exp there cost 3 % of a render. Every filter is even,
// f(-x) = f(x), and put() asks only for |x| <= radius. With 64 intervals
// the interpolation error is below h^2 max|f''| / 8 (h = radius / 64):
// 5e-4 of the default Gaussian's peak.
#pragma once

#include "renderer/render/filter.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace wb {

class FilterTable {
public:
    explicit FilterTable(const ReconstructionFilter& filter) : radius_(filter.radius()), scale_(Intervals / radius_) {
        // The last node is the radius itself (i / scale_ could round past it).
        for (int i = 0; i < Intervals; ++i) values_[i] = filter.eval(static_cast<float>(i) / scale_);
        values_[Intervals] = filter.eval(radius_);
    }

    float radius() const { return radius_; }
    float eval(float x) const {
        const float s = std::min(std::abs(x) * scale_, static_cast<float>(Intervals));
        const int i = std::min(static_cast<int>(s), Intervals - 1);
        const float t = s - static_cast<float>(i);
        return (1.0f - t) * values_[i] + t * values_[i + 1];
    }

private:
    static constexpr int Intervals = 64;
    float radius_, scale_;
    std::array<float, Intervals + 1> values_;
};

}  // namespace wb
