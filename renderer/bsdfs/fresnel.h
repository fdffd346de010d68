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

}  // namespace wb
