#include "renderer/bsdfs/fresnel.h"

#include "renderer/core/math.h"

namespace wb {

FresnelResult fresnel_dielectric(float cos_theta_i, float eta) {
    const bool outside = cos_theta_i >= 0.0f;
    const float eta_it = outside ? eta : 1.0f / eta;
    const float eta_ti = outside ? 1.0f / eta : eta;
    if (eta == 1.0f) return {0.0f, -cos_theta_i, 1.0f, 1.0f};

    // Snell: sin_t = eta_ti sin_i
    const float cos_t2 = 1.0f - eta_ti * eta_ti * std::max(0.0f, 1.0f - cos_theta_i * cos_theta_i);
    if (cos_t2 <= 0.0f) return {1.0f, 0.0f, eta_it, eta_ti};

    const float cos_i = std::abs(cos_theta_i);
    const float cos_t = std::sqrt(cos_t2);
    // r_s = (cos_i - eta cos_t) / (cos_i + eta cos_t), r_p = (eta cos_i - cos_t) / (eta cos_i + cos_t)
    const float r_s = (cos_i - eta_it * cos_t) / (cos_i + eta_it * cos_t);
    const float r_p = (eta_it * cos_i - cos_t) / (eta_it * cos_i + cos_t);
    const float f = std::min(1.0f, 0.5f * (r_s * r_s + r_p * r_p));
    return {f, outside ? -cos_t : cos_t, eta_it, eta_ti};
}

}  // namespace wb
