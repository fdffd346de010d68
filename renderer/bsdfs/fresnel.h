// Unpolarised Fresnel reflectance of a dielectric interface.
#pragma once

namespace wb {

struct FresnelResult {
    float reflectance;  // F in [0, 1]; 1 under total internal reflection
    float cos_theta_t;  // cosine of the refracted direction, signed: opposite to cos_theta_i
    float eta_it;       // eta_t / eta_i along this crossing
    float eta_ti;       // eta_i / eta_t
};

// cos_theta_i is the cosine between the incident direction (pointing away)
// and the normal, negative when arriving from inside. eta = int_ior / ext_ior.
// Exact Fresnel equations (e.g. pbrt-v3 eq. 8.2-8.3); eta == 1 is exactly 0.
FresnelResult fresnel_dielectric(float cos_theta_i, float eta);

// 1 - F of a refraction whose two cosines are both known (signs ignored):
// cos_i on the incident side, cos_t on the other, eta_it = eta_t / eta_i.
// Symmetric under (cos_i, cos_t, eta_it) -> (cos_t, cos_i, 1 / eta_it), so
// f(wi, wo) and f(wo, wi) see the same value. Two cancellations are avoided:
// Snell's cos_t = sqrt(1 - eta_ti^2 sin^2) near the critical angle when light
// comes from the denser side (1 - F was 20 % off in float at 1e-3 from it),
// and 1 - F itself when F is close to 1 at grazing microfacets: with
// 1 - r^2 = (1 - r)(1 + r),
//   1 - F = 2 eta cos_i cos_t (1 / (cos_i + eta cos_t)^2 + 1 / (eta cos_i + cos_t)^2).
float fresnel_transmittance_pair(float cos_i, float cos_t, float eta_it);

}  // namespace wb
