#include "renderer/image/png.h"

#include "renderer/core/log.h"
#include "renderer/image/atomic_file.h"

#include <stb_image_write.h>

#include <cmath>

namespace wb {

uint8_t to_srgb8(float linear) {
    if (!(linear > 0.0f)) return 0;  // also NaN
    const float v = std::min(linear, 1.0f);
    // IEC 61966-2-1: 12.92 v below 0.0031308, else 1.055 v^(1/2.4) - 0.055.
    const float encoded = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return static_cast<uint8_t>(std::lround(encoded * 255.0f));
}

void write_png(const std::string& path, const Image& image) {
    const Image rgb = image.select(RgbChannels);
    std::vector<uint8_t> pixels(static_cast<size_t>(rgb.width()) * static_cast<size_t>(rgb.height()) * 3);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = to_srgb8(rgb.data()[i]);
    write_file_atomically(path, [&](const std::string& temp) {
        if (!stbi_write_png(temp.c_str(), rgb.width(), rgb.height(), 3, pixels.data(), rgb.width() * 3))
            throw InputError(path, 0, "cannot write PNG file");
    });
}

}  // namespace wb
