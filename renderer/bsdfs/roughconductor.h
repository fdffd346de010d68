// Rough conductor (Mitsuba `roughconductor`, material="none": F = 1, tinted
// by `specular_reflectance`): Torrance-Sparrow microfacet reflection with
// Smith shadowing, f = R D(h) G(wi, wo, h) / (4 cos_i cos_o)
// (Walter et al. 2007, eq. 20).
#pragma once

#include "renderer/bsdfs/rough_bsdf.h"

namespace wb {

class RoughConductor : public RoughBSDF {
public:
    explicit RoughConductor(const SceneNode& node);

    Color3f eval(const BSDFQuery& rec) const override;
    float pdf(const BSDFQuery& rec) const override;
    BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const override;
    // SIMD batches (bsdf_kernels.h); sample_n and pdf_n for visible normals,
    // and a variant of this class (the zoo) one at a time.
    void eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const override;
    void pdf_n(size_t n, const BSDFQuery* recs, float* out) const override;
    void sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const override;
    void sample_directions_n(const Vector3f& wi, size_t n, const VariateColumns& u, const SampledDirections& out) const override;
    std::string to_string() const override;

private:
    Color3f reflectance_;
};

}  // namespace wb
