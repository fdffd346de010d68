// Smooth conductor: a perfect mirror (Nori `mirror`; Mitsuba `conductor` with
// material="none", optionally tinted by `specular_reflectance`).
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/scene/scene_node.h"

namespace wb {

class SmoothConductor : public BSDF {
public:
    explicit SmoothConductor(const SceneNode& node);

    Color3f eval(const BSDFQuery& rec) const override;
    float pdf(const BSDFQuery& rec) const override;
    BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const override;
    bool is_delta() const override { return true; }
    std::string to_string() const override;

private:
    bool is_mirror_pair(const BSDFQuery& rec) const;
    Color3f reflectance_;
};

}  // namespace wb
