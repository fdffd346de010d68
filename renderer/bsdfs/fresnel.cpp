#include "renderer/bsdfs/fresnel.h"

#include "renderer/core/math.h"

namespace wb {
FresnelResult fresnel_dielectric(float cos_theta_i, float eta) {
    const bool outside = cos_theta_i >= 0.0f;
    const float eta_it = outside ? eta : 1.0f / eta;
    const float eta_ti = outside ? 1.0f / eta : eta;
    if (eta == 1.0f) return {0.0f, -cos_theta_i, 1.0f, 1.0f};

    // In double, and written so that nothing cancels for eta near 1 or near
    // the critical angle (measured against tests/data/mitsuba-values.json:
    // the textbook r_s = (c_i - e c_t) / (c_i + e c_t) in float was 1e-3 off
    // at eta 1.0001, where F ~ 1e-9). With e = eta_t / eta_i of this crossing
    // (1 / eta from inside, taken from eta itself so that 1 / eta is never
    // rounded) and e^2 - 1 = (eta - 1)(eta + 1) [/ -eta^2 from inside]:
    //   Snell:  e^2 c_t^2 = e^2 - 1 + c_i^2,
    //   r_s = (c_i - e c_t) / (c_i + e c_t) = -(e^2 - 1) / (c_i + e c_t)^2,
    //   r_p = (e c_i - c_t) / (e c_i + c_t) = (e^2 - 1) ((e^2 + 1) c_i^2 - 1) / (e^2 (e c_i + c_t)^2),
    // using c_i^2 - e^2 c_t^2 = 1 - e^2 and e^2 c_i^2 - c_t^2 = (e^2 - 1)((e^2 + 1) c_i^2 - 1) / e^2.
    const double n = eta, c = std::abs(static_cast<double>(cos_theta_i));
    const double n2_minus_1 = (n - 1.0) * (n + 1.0);
    const double e2 = outside ? n * n : 1.0 / (n * n);
    const double e2_minus_1 = outside ? n2_minus_1 : -n2_minus_1 / (n * n);
    const double cos_t2 = (e2_minus_1 + c * c) / e2;
    if (cos_t2 <= 0.0) return {1.0f, 0.0f, eta_it, eta_ti};

    const double cos_t = std::sqrt(cos_t2), e = std::sqrt(e2);
    const double s = c + e * cos_t, p = e * c + cos_t;
    const double r_s = -e2_minus_1 / (s * s);
    const double r_p = e2_minus_1 * ((e2 + 1.0) * c * c - 1.0) / (e2 * p * p);
    const float f = static_cast<float>(std::min(1.0, 0.5 * (r_s * r_s + r_p * r_p)));
    const float ct = static_cast<float>(cos_t);
    return {f, outside ? -ct : ct, eta_it, eta_ti};
}

float fresnel_transmittance_pair(float cos_i, float cos_t, float eta_it) {
    const float ci = std::abs(cos_i), ct = std::abs(cos_t);
    return 2.0f * eta_it * ci * ct * (1.0f / sqr(ci + eta_it * ct) + 1.0f / sqr(eta_it * ci + ct));
}

}  // namespace wb
