// A sample weight computed as f / pdf, forgetting |cos(theta_o)|.
#include "renderer/bsdfs/diffuse.h"
#include "renderer/bsdfs/zoo/zoo.h"

namespace wb {
namespace {

class DiffuseWeightMissingCosine : public Diffuse {
public:
    using Diffuse::Diffuse;

    BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const override {
        BSDFSample s = Diffuse::sample(rec, u_lobe, u);
        // BUG: weight = f / pdf instead of f |cos_o| / pdf.
        if (s.pdf > 0.0f) s.weight /= std::abs(rec.wo.z());
        return s;
    }
    std::string to_string() const override { return "zoo/diffuse_weight_missing_cosine"; }
};

}  // namespace

BSDFCatalogEntry zoo_diffuse_weight_missing_cosine() {
    return make_zoo_entry("diffuse_weight_missing_cosine", "diffuse", "sample weight is f/pdf: the cos(theta_o) factor is missing",
                          "consistency", {{"reflectance", Color3f(0.5f, 0.5f, 0.5f)}}, &create_bug<DiffuseWeightMissingCosine>, 30.0f);
}

}  // namespace wb
