// Rough dielectric that keeps eta = int/ext when light arrives from inside:
// the half-vector and Jacobian of eval and pdf use the wrong eta.
#include "renderer/bsdfs/roughdielectric.h"
#include "renderer/bsdfs/zoo/zoo.h"

namespace wb {
namespace {

class EtaNotFlipped : public RoughDielectric {
public:
    using RoughDielectric::RoughDielectric;
    std::string to_string() const override { return "zoo/roughdielectric_eta_not_flipped"; }

protected:
    // BUG: 1/eta is expected when cos_theta_i < 0.
    double relative_eta(float) const override { return eta(); }
};

}  // namespace

BSDFCatalogEntry zoo_roughdielectric_eta_not_flipped() {
    // theta > 90 degrees: wi inside the medium, where the bug lives.
    return make_zoo_entry("roughdielectric_eta_not_flipped", "roughdielectric",
                          "rough dielectric does not invert eta for light arriving from inside", "chi2",
                          {{"distribution", std::string("ggx")}, {"alpha", 0.3f}, {"int_ior", 1.5f},
                           {"ext_ior", 1.0f}},
                          &create_bug<EtaNotFlipped>, 160.0f);
}

}  // namespace wb
