#include "renderer/render/image_block.h"

#include <cmath>

namespace wb {

int ImageBlock::margin_for(const ReconstructionFilter& filter) {
    // A sample in pixel [i, i + 1) reaches pixel j when |j + 1/2 - p| <= r,
    // i.e. j >= i - (r - 1/2); floor(r + 1/2) > r - 1/2 covers the equality.
    return static_cast<int>(std::floor(filter.radius() + 0.5f));
}

ImageBlock::ImageBlock(const Point2i& tile_offset, const Vector2i& tile_size, const ReconstructionFilter& filter)
    : filter_(filter),
      offset_(tile_offset - Point2i::Constant(margin_for(filter))),
      size_(tile_size + Vector2i::Constant(2 * margin_for(filter))),
      pixels_(static_cast<size_t>(size_.x()) * static_cast<size_t>(size_.y())) {}

void ImageBlock::clear() { std::fill(pixels_.begin(), pixels_.end(), ShiftedSums{}); }

void ImageBlock::put(const Point2f& film, const Color3f& value) {
    // Block-relative position; pixel i has its centre at i + 1/2.
    const Point2f p = film - offset_.cast<float>() - Point2f::Constant(0.5f);
    const float r = filter_.radius();
    const int x0 = std::max(0, static_cast<int>(std::ceil(p.x() - r)));
    const int x1 = std::min(size_.x() - 1, static_cast<int>(std::floor(p.x() + r)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(p.y() - r)));
    const int y1 = std::min(size_.y() - 1, static_cast<int>(std::floor(p.y() + r)));
    if (x0 > x1 || y0 > y1) return;

    weights_x_.resize(static_cast<size_t>(x1 - x0 + 1));
    for (int x = x0; x <= x1; ++x) weights_x_[x - x0] = filter_.eval(static_cast<float>(x) - p.x());

    // Separable filter: w(dx, dy) = f(dx) f(dy).
    const Eigen::Array3d sample = value.cast<double>();
    for (int y = y0; y <= y1; ++y) {
        const double weight_y = filter_.eval(static_cast<float>(y) - p.y());
        if (weight_y == 0.0) continue;
        ShiftedSums* row = &pixels_[index(x0, y)];
        for (int x = x0; x <= x1; ++x) row[x - x0].add(sample, weight_y * weights_x_[x - x0]);
    }
}

}  // namespace wb
