#include "renderer/bsdfs/plugin_bsdf.h"

namespace wb {
namespace {

wb_vec3 to_abi(const Vector3f& v) { return {v.x(), v.y(), v.z()}; }
Vector3f from_abi(const wb_vec3& v) { return {v.x, v.y, v.z}; }
Color3f from_abi(const wb_rgb& c) { return {c.r, c.g, c.b}; }
wb_measure to_abi(Measure m) { return m == Measure::Discrete ? WB_MEASURE_DISCRETE : WB_MEASURE_SOLID_ANGLE; }

// The lobe a sampled direction belongs to: the ABI reports only its measure
// and side, which is all the lobe is used for (the chi2 pilot's mixture
// components and the GUI's colours).
Lobe lobe_of(const Vector3f& wi, const Vector3f& wo, Measure measure) {
    const bool transmitted = wi.z() * wo.z() < 0;
    if (measure == Measure::Discrete) return transmitted ? Lobe::SpecularTransmission : Lobe::SpecularReflection;
    return transmitted ? Lobe::GlossyTransmission : Lobe::GlossyReflection;
}

}  // namespace

PluginBSDF::PluginBSDF(std::shared_ptr<const PluginLibrary> lib, int index, const SceneNode& node)
    : lib_(std::move(lib)), type_(lib_->table().bsdfs[index]) {
    const std::vector<DeclaredParam>& params = lib_->bsdf_params(index);
    const std::vector<wb_param_value> values = read_param_values(params, node.props);
    object_ = create_plugin_object(type_.create, values, fmt::format("plugin bsdf '{}' ({})", type_.name, lib_->path()),
                                   node.location());
    description_ = fmt::format("{} [plugin {}]", type_.name, lib_->name());
}

PluginBSDF::~PluginBSDF() { type_.destroy(object_); }

Color3f PluginBSDF::eval(const BSDFQuery& rec) const {
    return from_abi(type_.eval(object_, to_abi(rec.wi), to_abi(rec.wo), to_abi(rec.measure)));
}

float PluginBSDF::pdf(const BSDFQuery& rec) const {
    return type_.pdf(object_, to_abi(rec.wi), to_abi(rec.wo), to_abi(rec.measure));
}

BSDFSample PluginBSDF::sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const {
    const wb_bsdf_sample s = type_.sample(object_, to_abi(rec.wi), u_lobe, u.x(), u.y());
    rec.wo = from_abi(s.wo);
    rec.eta = s.eta;
    rec.measure = s.measure == WB_MEASURE_DISCRETE ? Measure::Discrete : Measure::SolidAngle;
    rec.lobe = s.pdf > 0 ? lobe_of(rec.wi, rec.wo, rec.measure) : Lobe::None;
    return {from_abi(s.weight), s.pdf};
}

}  // namespace wb
