// Smooth dielectric interface (Mitsuba `dielectric`, Nori `dielectric`):
// Fresnel-weighted specular reflection and refraction. Transport mode is
// radiance: refraction scales by 1/eta^2 (Veach 1997, sec. 5.2).
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/scene/scene_node.h"

namespace wb {

class SmoothDielectric : public BSDF {
public:
    explicit SmoothDielectric(const SceneNode& node);

    Color3f eval(const BSDFQuery& rec) const override;
    float pdf(const BSDFQuery& rec) const override;
    BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const override;
    bool is_delta() const override { return true; }
    bool has_transmission() const override { return true; }
    std::string to_string() const override;

private:
    struct Lobes {
        Color3f value = Color3f::Zero();  // eval
        float pdf = 0.0f;
    };
    Lobes evaluate(const BSDFQuery& rec) const;

    float eta_;  // int_ior / ext_ior
    Color3f reflectance_, transmittance_;
};

}  // namespace wb
