// Rough dielectric whose generalised half-vector is not flipped to the +z
// side: refracted directions get h on the wrong side and a zero pdf.
#include "renderer/bsdfs/roughdielectric.h"
#include "renderer/bsdfs/zoo/zoo.h"

namespace wb {
namespace {

class HalfVectorNotFlipped : public RoughDielectric {
public:
    using RoughDielectric::RoughDielectric;
    std::string to_string() const override { return "zoo/roughdielectric_half_vector_not_flipped"; }

protected:
    HalfVector half_vector(const Vector3f& wi, const Vector3f& wo, double eta) const override {
        // BUG: h = normalize(wi + eta wo), whatever the sign of h.z.
        return with_half_vector(wi, wo, (wi + static_cast<float>(eta) * wo).normalized(), eta);
    }
};

}  // namespace

BSDFCatalogEntry zoo_roughdielectric_half_vector_not_flipped() {
    return make_zoo_entry("roughdielectric_half_vector_not_flipped", "roughdielectric",
                          "generalised half-vector of refraction not flipped to the +z side", "chi2",
                          {{"distribution", std::string("ggx")}, {"alpha", 0.3f}, {"int_ior", 1.5f},
                           {"ext_ior", 1.0f}},
                          &create_bug<HalfVectorNotFlipped>, 30.0f);
}

}  // namespace wb
