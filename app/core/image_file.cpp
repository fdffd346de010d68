#include "app/core/image_file.h"

#include "renderer/core/log.h"
#include "renderer/image/exr.h"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace wb::gui {

namespace {

// Inverse of the sRGB transfer function (IEC 61966-2-1).
float srgb_to_linear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

Image load_png(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
    if (!data) throw InputError(path, 0, std::string("cannot read image: ") + stbi_failure_reason());
    Image image(w, h, RgbChannels);
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h * 3; ++i) image.data()[i] = srgb_to_linear(data[i] / 255.0f);
    stbi_image_free(data);
    return image;
}

}  // namespace

Image load_image_file(const std::string& path) {
    if (!std::filesystem::exists(path)) throw InputError(path, 0, "no such file");
    const std::string ext = lower_extension(path);
    if (ext == ".exr") return read_exr(path).image;
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".bmp")
        return load_png(path);
    throw InputError(path, 0, "expected an .exr or .png image");
}

}  // namespace wb::gui
