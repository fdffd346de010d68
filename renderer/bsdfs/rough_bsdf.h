// Shared base of the microfacet BSDFs with Mitsuba's parameters
// (roughconductor, roughdielectric): the distribution and how its normals
// are sampled. The two sampling hooks are virtual so that a variant can
// change the strategy (roughdielectric's widened lobe, the zoo's defects)
// without copying the BSDF.
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/scene/scene_node.h"
#include "renderer/warps/microfacet.h"

namespace wb {

class RoughBSDF : public BSDF {
public:
    explicit RoughBSDF(const SceneNode& node);

    const MicrofacetDistribution& distribution() const { return dist_; }
    bool samples_visible_normals() const { return sample_visible_; }

protected:
    // Samples a microfacet normal for wi in the upper hemisphere.
    virtual Vector3f sample_normal(const Vector3f& wi, const Point2f& u) const;
    // Density of sample_normal(wi, .) at m (solid angle of m).
    virtual float normal_pdf(const Vector3f& wi, const Vector3f& m) const;

    std::string parameters() const;

    MicrofacetDistribution dist_;
    bool sample_visible_;
};

}  // namespace wb
