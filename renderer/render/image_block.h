// A rectangle of per-pixel sample statistics that one tile renders into.
//
// A sample at film position p counts for every pixel whose centre lies
// within the filter radius, so a tile's samples reach up to `margin` pixels
// beyond it. Each tile therefore owns a block covering the tile plus that
// margin; blocks are merged into the Film afterwards in a fixed order, which
// keeps rendering race-free and the result independent of thread count.
#pragma once

#include "renderer/render/filter.h"
#include "renderer/render/filter_table.h"
#include "renderer/render/weighted_welford.h"

#include <vector>

namespace wb {

class ImageBlock {
public:
    // Block for the tile [tile_offset, tile_offset + tile_size) of the film.
    ImageBlock(const Point2i& tile_offset, const Vector2i& tile_size, const ReconstructionFilter& filter);

    // How many pixels beyond its own a sample can reach.
    static int margin_for(const ReconstructionFilter& filter);

    // Film coordinates of the block's first pixel (may be negative) and its size.
    const Point2i& offset() const { return offset_; }
    const Vector2i& size() const { return size_; }

    // Adds a sample of value `value` taken at film position `film`, weighted
    // by the filter at each pixel centre it reaches.
    void put(const Point2f& film, const Color3f& value);
    void clear();

    // The statistics of the samples pixel (x, y) received.
    WeightedWelford at(int x, int y) const { return pixels_[index(x, y)].statistics(); }
    // Memory held by the per-pixel sums.
    size_t buffer_bytes() const { return pixels_.size() * sizeof(ShiftedSums); }

private:
    size_t index(int x, int y) const { return static_cast<size_t>(y) * static_cast<size_t>(size_.x()) + static_cast<size_t>(x); }

    FilterTable filter_;
    Point2i offset_;
    Vector2i size_;
    std::vector<ShiftedSums> pixels_;
    std::vector<float> weights_x_;  // scratch for put()
};

}  // namespace wb
