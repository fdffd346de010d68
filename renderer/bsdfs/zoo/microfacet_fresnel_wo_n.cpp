// Nori microfacet with the Fresnel term evaluated at the macro-surface angle
// of wo (wo.n) instead of the microfacet angle wi.m: eval is no longer
// reciprocal.
#include "renderer/bsdfs/fresnel.h"
#include "renderer/bsdfs/nori_microfacet.h"
#include "renderer/bsdfs/zoo/zoo.h"

namespace wb {
namespace {

class MicrofacetFresnelWoN : public NoriMicrofacet {
public:
    using NoriMicrofacet::NoriMicrofacet;
    std::string to_string() const override { return "zoo/microfacet_fresnel_wo_n"; }

protected:
    float coating_fresnel(const Vector3f&, const Vector3f& wo, const Vector3f&) const override {
        // BUG: F(wo.n) instead of F(wi.m).
        return fresnel_dielectric(wo.z(), eta()).reflectance;
    }
};

}  // namespace

BSDFCatalogEntry zoo_microfacet_fresnel_wo_n() {
    return make_zoo_entry("microfacet_fresnel_wo_n", "microfacet",
                          "Fresnel evaluated with wo.n instead of wi.m (breaks reciprocity)", "consistency",
                          {{"alpha", 0.3f}, {"kd", Color3f(0.0f, 0.0f, 0.0f)}, {"int_ior", 1.5046f},
                           {"ext_ior", 1.000277f}},
                          &create_bug<MicrofacetFresnelWoN>, 75.0f);
}

}  // namespace wb
