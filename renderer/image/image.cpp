#include "renderer/image/image.h"

#include "renderer/core/log.h"

#include <algorithm>

namespace wb {

Image::Image(int width, int height, std::vector<std::string> channels)
    : width_(width), height_(height), channels_(std::move(channels)),
      data_(static_cast<size_t>(std::max(width, 0)) * static_cast<size_t>(std::max(height, 0)) * channels_.size(), 0.0f) {}

std::optional<int> Image::channel_index(const std::string& name) const {
    const auto it = std::find(channels_.begin(), channels_.end(), name);
    if (it == channels_.end()) return std::nullopt;
    return static_cast<int>(it - channels_.begin());
}

bool Image::has_channels(const std::vector<std::string>& names) const {
    return std::all_of(names.begin(), names.end(), [&](const std::string& n) { return channel_index(n).has_value(); });
}

Color3f Image::color(int x, int y, int first) const {
    const float* p = &data_[offset(x, y) + first];
    return {p[0], p[1], p[2]};
}

void Image::set_color(int x, int y, const Color3f& c, int first) {
    float* p = &data_[offset(x, y) + first];
    p[0] = c.x();
    p[1] = c.y();
    p[2] = c.z();
}

Image Image::select(const std::vector<std::string>& names) const {
    std::vector<int> source;
    for (const auto& name : names) {
        const auto index = channel_index(name);
        if (!index) throw InputError(fmt::format("image has no channel '{}'", name));
        source.push_back(*index);
    }
    Image out(width_, height_, names);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x)
            for (size_t c = 0; c < source.size(); ++c) out.at(x, y, static_cast<int>(c)) = at(x, y, source[c]);
    return out;
}

}  // namespace wb
