// False-colour display of scalar images (error and p-value maps), with a
// colour bar. The palettes are piecewise linear through a few sRGB control
// colours; the report's JavaScript reads the same control points (see
// palette_stops) so that both draw identical colours.
#pragma once

#include "renderer/core/color.h"
#include "renderer/image/image.h"

#include <vector>

namespace wb::compare {

// Sequential: dark to bright, for magnitudes. Diverging: blue, white, red
// around zero, for signed errors.
enum class Palette { Sequential, Diverging };

// sRGB display colours (0..1) at evenly spaced positions 0..1.
const std::vector<Color3f>& palette_stops(Palette palette);

// The display colour at t (clamped to [0, 1]); NaN shows as magenta.
Color3f palette_color(Palette palette, double t);

struct ValueRange {
    double low = 0, high = 1;
};

// A range that ignores the brightest 0.5 % of the map's finite values
// (fireflies would otherwise wash out everything else); symmetric about 0
// when `symmetric`.
ValueRange robust_range(const Image& scalar, bool symmetric);

// Channel 0 of `scalar` mapped through the palette as a linear RGB image
// (ready for write_png), with a colour bar of `bar_height` rows under it.
Image false_color(const Image& scalar, ValueRange range, Palette palette, int bar_height = 8);

}  // namespace wb::compare
