#include "renderer/bsdfs/conductor.h"

#include "renderer/bsdfs/bsdf_params.h"
#include "renderer/bsdfs/shading.h"

namespace wb {

SmoothConductor::SmoothConductor(const SceneNode& node)
    : reflectance_(read_albedo(node.props, "specular_reflectance", Color3f::Ones())) {
    require_material_none(node.props);
}

bool SmoothConductor::is_mirror_pair(const BSDFQuery& rec) const {
    return rec.measure == Measure::Discrete && rec.wi.z() > 0.0f && rec.wo.z() > 0.0f &&
           matches_delta(rec.wo, reflect_z(rec.wi));
}

Color3f SmoothConductor::eval(const BSDFQuery& rec) const {
    // The Dirac lobe R delta(wo - reflect(wi)) / |cos theta_o|, reported as
    // its coefficient so that eval |cos| / pdf is the sample weight R.
    return is_mirror_pair(rec) ? Color3f(reflectance_ / rec.wo.z()) : Color3f::Zero();
}

float SmoothConductor::pdf(const BSDFQuery& rec) const { return is_mirror_pair(rec) ? 1.0f : 0.0f; }

BSDFSample SmoothConductor::sample(BSDFQuery& rec, float, const Point2f&) const {
    if (rec.wi.z() <= 0.0f) return no_sample(rec);
    rec.wo = reflect_z(rec.wi);
    rec.measure = Measure::Discrete;
    rec.lobe = Lobe::SpecularReflection;
    rec.eta = 1.0f;
    return {reflectance_, 1.0f};
}

std::string SmoothConductor::to_string() const {
    return fmt::format("conductor(material=none, specular_reflectance=[{}, {}, {}])", reflectance_.x(),
                       reflectance_.y(), reflectance_.z());
}

}  // namespace wb
