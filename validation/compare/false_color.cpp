#include "validation/compare/false_color.h"

#include <algorithm>
#include <cmath>

namespace wb::compare {

namespace {

// Inverse of the sRGB transfer function (IEC 61966-2-1).
float srgb_to_linear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

Color3f to_linear(const Color3f& srgb) {
    return {srgb_to_linear(srgb[0]), srgb_to_linear(srgb[1]), srgb_to_linear(srgb[2])};
}

}  // namespace

const std::vector<Color3f>& palette_stops(Palette palette) {
    // Hand-picked ramps, increasing in lightness for the sequential one.
    static const std::vector<Color3f> sequential{{0.05f, 0.03f, 0.15f}, {0.25f, 0.12f, 0.45f}, {0.10f, 0.40f, 0.60f},
                                                 {0.15f, 0.65f, 0.55f}, {0.60f, 0.85f, 0.30f}, {1.00f, 0.95f, 0.40f}};
    static const std::vector<Color3f> diverging{{0.15f, 0.30f, 0.75f}, {0.55f, 0.70f, 0.95f}, {0.97f, 0.97f, 0.97f},
                                                {0.95f, 0.65f, 0.50f}, {0.75f, 0.12f, 0.15f}};
    return palette == Palette::Sequential ? sequential : diverging;
}

Color3f palette_color(Palette palette, double t) {
    if (std::isnan(t)) return {1.0f, 0.0f, 1.0f};
    const std::vector<Color3f>& stops = palette_stops(palette);
    const double position = std::clamp(t, 0.0, 1.0) * double(stops.size() - 1);
    const size_t i = std::min(size_t(position), stops.size() - 2);
    const float f = float(position - double(i));
    return (1.0f - f) * stops[i] + f * stops[i + 1];
}

ValueRange robust_range(const Image& scalar, bool symmetric) {
    std::vector<float> values;
    values.reserve(size_t(scalar.width()) * scalar.height());
    for (int y = 0; y < scalar.height(); ++y)
        for (int x = 0; x < scalar.width(); ++x)
            if (std::isfinite(scalar.at(x, y, 0))) values.push_back(std::abs(scalar.at(x, y, 0)));
    if (values.empty()) return {};
    const size_t k = std::min(values.size() - 1, size_t(0.995 * double(values.size())));
    std::nth_element(values.begin(), values.begin() + long(k), values.end());
    const double high = values[k] > 0 ? values[k] : 1.0;
    return {symmetric ? -high : 0.0, high};
}

Image false_color(const Image& scalar, ValueRange range, Palette palette, int bar_height) {
    Image out(scalar.width(), scalar.height() + bar_height, RgbChannels);
    const double span = range.high > range.low ? range.high - range.low : 1.0;
    for (int y = 0; y < scalar.height(); ++y)
        for (int x = 0; x < scalar.width(); ++x)
            out.set_color(x, y, to_linear(palette_color(palette, (scalar.at(x, y, 0) - range.low) / span)));
    for (int y = scalar.height(); y < out.height(); ++y)
        for (int x = 0; x < scalar.width(); ++x)
            out.set_color(x, y, to_linear(palette_color(palette, (x + 0.5) / scalar.width())));
    return out;
}

}  // namespace wb::compare
