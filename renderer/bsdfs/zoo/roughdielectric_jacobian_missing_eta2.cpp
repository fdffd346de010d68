// Rough dielectric whose refraction Jacobian dω_h/dω_o lacks the eta^2 of
// Walter et al. 2007, eq. 17.
#include "renderer/bsdfs/roughdielectric.h"
#include "renderer/bsdfs/zoo/zoo.h"

namespace wb {
namespace {

class JacobianMissingEta2 : public RoughDielectric {
public:
    using RoughDielectric::RoughDielectric;
    std::string to_string() const override { return "zoo/roughdielectric_jacobian_missing_eta2"; }

protected:
    float refraction_jacobian(const HalfVector& hv, double eta) const override {
        // BUG: |wo.h| / (wi.h + eta wo.h)^2 without the eta^2.
        return RoughDielectric::refraction_jacobian(hv, eta) / static_cast<float>(eta * eta);
    }
};

}  // namespace

BSDFCatalogEntry zoo_roughdielectric_jacobian_missing_eta2() {
    return make_zoo_entry("roughdielectric_jacobian_missing_eta2", "roughdielectric",
                          "rough-dielectric refraction pdf misses the eta^2 of its Jacobian (Walter eq. 17)", "chi2",
                          {{"distribution", std::string("ggx")}, {"alpha", 0.3f}, {"int_ior", 1.5f},
                           {"ext_ior", 1.0f}},
                          &create_bug<JacobianMissingEta2>, 30.0f);
}

}  // namespace wb
