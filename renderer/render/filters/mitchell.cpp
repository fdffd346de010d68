// Mitchell-Netravali cubic filter (Mitchell and Netravali 1988,
// "Reconstruction Filters in Computer Graphics", eq. 8), its natural support
// [-2, 2] stretched to [-radius, radius] as in Nori.
#include "renderer/render/filters/filters.h"

#include <fmt/format.h>

namespace wb {
namespace {

class MitchellFilter final : public ReconstructionFilter {
public:
    MitchellFilter(float radius, float b, float c) : radius_(radius), b_(b), c_(c) {}
    float radius() const override { return radius_; }

    float eval(float x) const override {
        const float s = std::abs(2.0f * x / radius_);
        const float s2 = s * s, s3 = s2 * s;
        // k(s) = 1/6 * ((12 - 9B - 6C) s^3 + (-18 + 12B + 6C) s^2 + (6 - 2B))        for s < 1
        //        1/6 * ((-B - 6C) s^3 + (6B + 30C) s^2 + (-12B - 48C) s + (8B + 24C)) for 1 <= s < 2
        if (s < 1.0f)
            return ((12 - 9 * b_ - 6 * c_) * s3 + (-18 + 12 * b_ + 6 * c_) * s2 + (6 - 2 * b_)) / 6.0f;
        if (s < 2.0f)
            return ((-b_ - 6 * c_) * s3 + (6 * b_ + 30 * c_) * s2 + (-12 * b_ - 48 * c_) * s +
                    (8 * b_ + 24 * c_)) / 6.0f;
        return 0.0f;
    }

    std::string to_string() const override {
        return fmt::format("MitchellFilter[radius={}, B={}, C={}]", radius_, b_, c_);
    }

private:
    float radius_, b_, c_;
};

// Mitsuba names the parameters B and C; Nori's B and C reach us lower-cased
// by the Nori loader's camelCase-to-snake_case mapping.
float read_parameter(const Properties& props, const std::string& upper, const std::string& lower) {
    const std::string& name = props.has(lower) ? lower : upper;
    return props.get_float_in(name, 1.0f / 3.0f, -2.0f, 2.0f);
}

}  // namespace

std::unique_ptr<ReconstructionFilter> make_mitchell_filter(const Properties& props) {
    const float b = read_parameter(props, "B", "b");
    const float c = read_parameter(props, "C", "c");
    return std::make_unique<MitchellFilter>(read_filter_radius(props, 2.0f), b, c);
}

}  // namespace wb
