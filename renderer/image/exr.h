// OpenEXR files: all channels of an Image as 32-bit float, plus the header
// attributes a render records about itself.
#pragma once

#include "renderer/image/image.h"

#include <cstdint>
#include <optional>
#include <string>

namespace wb {

// Header attributes, each written only when set. In the file: spp (int),
// seconds (float), seed (string holding the decimal 64-bit value),
// integrator (string), partial (int, 0 or 1: the render was interrupted and
// holds only the passes completed before).
struct RenderAttributes {
    std::optional<int> spp;
    std::optional<float> seconds;
    std::optional<uint64_t> seed;
    std::optional<std::string> integrator;
    std::optional<bool> partial;
};

struct ExrFile {
    Image image;
    RenderAttributes attributes;
};

// Writes atomically (temporary file + rename). Throws InputError when the
// file cannot be written.
void write_exr(const std::string& path, const Image& image, const RenderAttributes& attributes = {});

// Reads every channel as float. Channels of the render layout come first in
// layout order (R, G, B, variance.R, variance.G, variance.B, n_eff), any
// others follow by name. Throws InputError for a missing, unreadable,
// corrupt or truncated file.
ExrFile read_exr(const std::string& path);

}  // namespace wb
