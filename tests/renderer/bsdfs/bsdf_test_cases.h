// Shared by the BSDF tests: BSDF configurations and a sampling loop.
#pragma once

#include "renderer/bsdfs/catalog.h"
#include "renderer/bsdfs/factory.h"
#include "renderer/core/pcg32.h"

#include <string>
#include <utility>
#include <vector>

namespace wb::test {

using Params = std::vector<std::pair<std::string, std::string>>;

struct BSDFCase {
    std::string type;
    Params params;
    std::string name() const {
        std::string s = type;
        for (const auto& [k, v] : params) s += " " + k + "=" + v;
        return s;
    }
    std::unique_ptr<BSDF> create() const { return create_bsdf(make_bsdf_node(type, params)); }
};

// The correct BSDFs over a spread of parameters.
inline std::vector<BSDFCase> correct_cases() {
    std::vector<BSDFCase> cases = {
        {"diffuse", {}},
        {"diffuse", {{"reflectance", "0.9,0.2,0.05"}}},
        {"mirror", {}},
        {"conductor", {{"specular_reflectance", "0.8,0.6,0.4"}}},
        {"dielectric", {}},
        {"dielectric", {{"int_ior", "water"}, {"ext_ior", "air"}}},
        {"dielectric", {{"int_ior", "2.4"}, {"ext_ior", "1"}}},
        {"dielectric", {{"int_ior", "1"}, {"ext_ior", "1"}}},
        {"microfacet", {}},
        {"microfacet", {{"alpha", "0.5"}, {"kd", "0.2,0.3,0.1"}}},
        {"twosided", {}},
    };
    for (const char* dist : {"beckmann", "ggx"})
        for (const char* alpha : {"0.05", "0.3", "1"})
            for (const char* visible : {"true", "false"}) {
                cases.push_back({"roughconductor", {{"distribution", dist}, {"alpha", alpha}, {"sample_visible", visible}}});
                for (const char* ior : {"1.01", "1.5", "2.4"})
                    cases.push_back({"roughdielectric",
                                     {{"distribution", dist},
                                      {"alpha", alpha},
                                      {"sample_visible", visible},
                                      {"int_ior", ior},
                                      {"ext_ior", "1"}}});
            }
    cases.push_back({"roughdielectric", {{"int_ior", "1"}, {"ext_ior", "1"}}});
    return cases;
}

// Incidence angles in degrees; above 90 is below the surface (inside).
inline const std::vector<float>& incidence_angles() {
    static const std::vector<float> angles = {0.0f, 30.0f, 60.0f, 85.0f, 120.0f, 160.0f, 180.0f};
    return angles;
}

inline Vector3f incident(float theta_deg, float phi_deg = 25.0f) {
    return spherical_direction(deg_to_rad(theta_deg), deg_to_rad(phi_deg));
}

struct Drawn {
    BSDFQuery rec;
    BSDFSample s;
};

// Calls f(drawn) for `count` samples of bsdf at wi, fixed seed.
template <typename F>
void for_samples(const BSDF& bsdf, const Vector3f& wi, int count, F f, uint64_t seed = 1) {
    PCG32 rng(seed, 54);
    for (int i = 0; i < count; ++i) {
        Drawn d;
        d.rec = BSDFQuery(wi);
        const float u_lobe = rng.next_float();
        const Point2f u(rng.next_float(), rng.next_float());
        d.s = bsdf.sample(d.rec, u_lobe, u);
        f(d);
    }
}

inline float relative_difference(float a, float b) {
    const float scale = std::max(std::abs(a), std::abs(b));
    return scale == 0.0f ? 0.0f : std::abs(a - b) / scale;
}

inline float relative_difference(const Color3f& a, const Color3f& b) {
    float r = 0.0f;
    for (int c = 0; c < 3; ++c) r = std::max(r, relative_difference(a[c], b[c]));
    return r;
}

}  // namespace wb::test

namespace wb::test {

// Silences warnings (e.g. alpha clamping) for the lifetime of the guard.
struct CapturedWarningsGuard {
    std::vector<std::string> messages;
    CapturedWarningsGuard() {
        set_warning_sink([this](const std::string& m) { messages.push_back(m); });
    }
    ~CapturedWarningsGuard() { set_warning_sink(nullptr); }
};

}  // namespace wb::test
