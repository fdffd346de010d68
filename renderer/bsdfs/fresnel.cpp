#include "renderer/bsdfs/fresnel.h"

#include "renderer/core/math.h"

namespace wb {
namespace {

// r_s = (cos_i - eta cos_t) / (cos_i + eta cos_t), r_p = (eta cos_i - cos_t) / (eta cos_i + cos_t)
// with non-negative cosines and eta = eta_t / eta_i.
float unpolarised_reflectance(float cos_i, float cos_t, float eta_it) {
    const float r_s = (cos_i - eta_it * cos_t) / (cos_i + eta_it * cos_t);
    const float r_p = (eta_it * cos_i - cos_t) / (eta_it * cos_i + cos_t);
    return std::min(1.0f, 0.5f * (r_s * r_s + r_p * r_p));
}

}  // namespace

FresnelResult fresnel_dielectric(float cos_theta_i, float eta) {
    const bool outside = cos_theta_i >= 0.0f;
    const float eta_it = outside ? eta : 1.0f / eta;
    const float eta_ti = outside ? 1.0f / eta : eta;
    if (eta == 1.0f) return {0.0f, -cos_theta_i, 1.0f, 1.0f};

    // Snell: sin_t = eta_ti sin_i. In double: near the critical angle the
    // difference cancels, and float would add its own round-off to it.
    const double sin_i2 = std::max(0.0, 1.0 - double(cos_theta_i) * cos_theta_i);
    const double cos_t2 = 1.0 - double(eta_ti) * eta_ti * sin_i2;
    if (cos_t2 <= 0.0) return {1.0f, 0.0f, eta_it, eta_ti};

    const float cos_t = static_cast<float>(std::sqrt(cos_t2));
    const float f = unpolarised_reflectance(std::abs(cos_theta_i), cos_t, eta_it);
    return {f, outside ? -cos_t : cos_t, eta_it, eta_ti};
}

float fresnel_transmittance_pair(float cos_i, float cos_t, float eta_it) {
    const float ci = std::abs(cos_i), ct = std::abs(cos_t);
    return 2.0f * eta_it * ci * ct * (1.0f / sqr(ci + eta_it * ct) + 1.0f / sqr(eta_it * ci + ct));
}

}  // namespace wb
