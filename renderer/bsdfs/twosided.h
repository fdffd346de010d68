// Two-sided wrapper (Mitsuba `twosided`): the nested reflective BSDF answers
// on both sides; from below, wi and wo are mirrored to the front side. A
// second child, when given, is used for the back side.
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/scene/scene_node.h"

#include <memory>

namespace wb {

class TwoSided : public BSDF {
public:
    explicit TwoSided(const SceneNode& node);

    Color3f eval(const BSDFQuery& rec) const override;
    float pdf(const BSDFQuery& rec) const override;
    BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const override;
    bool is_delta() const override { return front_->is_delta() && back_->is_delta(); }
    std::string to_string() const override;

private:
    // The side wi is on, and the query moved to that side's front.
    const BSDF& side(const BSDFQuery& rec, BSDFQuery& local) const;

    std::shared_ptr<BSDF> front_, back_;
};

}  // namespace wb
