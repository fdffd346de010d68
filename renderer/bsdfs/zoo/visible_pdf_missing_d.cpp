// Visible-normal sampling whose pdf forgets the D(m) factor.
#include "renderer/bsdfs/roughconductor.h"
#include "renderer/bsdfs/zoo/zoo.h"

namespace wb {
namespace {

class VisiblePdfMissingD : public RoughConductor {
public:
    using RoughConductor::RoughConductor;
    std::string to_string() const override { return "zoo/visible_pdf_missing_d"; }

protected:
    float normal_pdf(const Vector3f& wi, const Vector3f& m) const override {
        // BUG: G1(wi, m) max(0, wi.m) / cos(theta_i), without D(m).
        const float d = dist_.D(m);
        return d > 0.0f ? RoughConductor::normal_pdf(wi, m) / d : 0.0f;
    }
};

}  // namespace

BSDFCatalogEntry zoo_visible_pdf_missing_d() {
    return make_zoo_entry("visible_pdf_missing_d", "roughconductor", "visible-normal pdf G1 max(0, wi.m) D / cos_i is missing D",
                          "chi2",
                          {{"distribution", std::string("ggx")}, {"alpha", 0.3f}, {"sample_visible", true}},
                          &create_bug<VisiblePdfMissingD>, 30.0f);
}

}  // namespace wb
