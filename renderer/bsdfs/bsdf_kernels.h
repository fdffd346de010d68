// SIMD kernels of the built-in BSDFs (bsdf_kernels.cpp, one build per
// instruction set; renderer/core/simd_isa.h), composed of the same lane
// formulas as the one-sample code.
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/core/simd_isa.h"

#include <cstdint>

namespace wb {
// How a batched sample ended: failed before wo was chosen, failed after
// (rec.wo already set, as the one-sample code leaves it), or sampled.
enum class SampleStatus : int { NoDirection = 0, Rejected = 1, Sampled = 2 };

// The distribution of a rough BSDF as the kernels take it: its roughness,
// its type and the G1 its eval reports (Walter's rational one for Beckmann).
struct MicrofacetParams {
    float alpha_u, alpha_v;
    bool beckmann, walter_g1;
    bool visible;  // sample_visible: normals sampled by their visible distribution
};

// Where a batched sample kernel writes the result of query i: wo, the weight
// without the BSDF's colour, the pdf and the status; a rough dielectric also
// the path's eta and whether the reflection lobe was chosen; Nori's
// microfacet whether its specular lobe was chosen, and f's specular term.
struct SampleArrays {
    Vector3f* wo;
    float* weight;
    float* pdf;
    SampleStatus* status;
    float* eta = nullptr;
    uint8_t* reflected = nullptr;
    // Nori's microfacet, whose weight mixes in kd: f's specular term at wo.
    float* specular = nullptr;
    // BSDF::sample_directions_n: wo as columns (`wo` null) and whether it
    // was sampled; weight, pdf, status and eta may then be null (not computed).
    float* wo_x = nullptr;
    float* wo_y = nullptr;
    float* wo_z = nullptr;
    uint8_t* sampled = nullptr;
};

// The queries of a sample kernel: wi of each BSDFQuery, or one wi for all
// (`recs` null: BSDF::sample_directions_n), and the variates as pairs or as
// the columns u_x, u_y (`u` null).
struct SampleInputs {
    const BSDFQuery* recs = nullptr;
    Vector3f wi = Vector3f::UnitZ();
    const float* u_lobe = nullptr;
    const Point2f* u = nullptr;
    const float* u_x = nullptr;
    const float* u_y = nullptr;
};
}  // namespace wb

// RoughConductor::sample (visible normals or not: MicrofacetParams::visible):
// wo, the weight without the reflectance, the pdf and the status of each query.
WB_SIMD_DECLARE(void, rough_conductor_sample_n,
                (size_t n, const wb::SampleInputs& in, const wb::MicrofacetParams& dist, const wb::SampleArrays& out))
// RoughDielectric::sample for eta != 1 (int_ior / ext_ior): the normals
// drawn from `normals` (RoughDielectric::sampling_distribution: the BSDF's
// own, or Walter's widened lobe of the queries' common |wi.z|), D and G of `dist`.
WB_SIMD_DECLARE(void, rough_dielectric_sample_n,
                (size_t n, const wb::SampleInputs& in, const wb::MicrofacetParams& dist, const wb::MicrofacetParams& normals, float eta,
                 const wb::SampleArrays& out))
// RoughConductor::eval (without the reflectance) and pdf of each query; either output may be null (not computed).
WB_SIMD_DECLARE(void, rough_conductor_eval_pdf_n,
                (size_t n, const wb::BSDFQuery* recs, const wb::MicrofacetParams& dist, float* value, float* pdf))
// RoughDielectric::eval (without the reflectance or transmittance: the lobe
// is that of wi.z wo.z) and pdf for eta != 1, the pdf's normals of `normals`.
WB_SIMD_DECLARE(void, rough_dielectric_eval_pdf_n,
                (size_t n, const wb::BSDFQuery* recs, const wb::MicrofacetParams& dist, const wb::MicrofacetParams& normals,
                 float eta, float* value, float* pdf))
// NoriMicrofacet::sample for eta != 1 (the coating's Beckmann alpha, eta and
// ks): wo, f's specular term at wo, the pdf, the status, the lobe.
WB_SIMD_DECLARE(void, nori_microfacet_sample_n,
                (size_t n, const wb::SampleInputs& in, float alpha, float eta, float ks, const wb::SampleArrays& out))
// NoriMicrofacet::eval's specular term and its pdf (either may be null).
WB_SIMD_DECLARE(void, nori_microfacet_eval_pdf_n,
                (size_t n, const wb::BSDFQuery* recs, float alpha, float eta, float ks, float* specular, float* pdf))
