// 8-bit sRGB PNG previews of linear colour images.
#pragma once

#include "renderer/image/image.h"

#include <cstdint>

namespace wb {

// sRGB opto-electronic transfer function (IEC 61966-2-1) of a linear value
// clamped to [0, 1], quantised to 8 bits; NaN maps to 0.
uint8_t to_srgb8(float linear);

// Writes channels R, G, B of `image` atomically. Throws InputError when the
// image lacks them or the file cannot be written.
void write_png(const std::string& path, const Image& image);

}  // namespace wb
