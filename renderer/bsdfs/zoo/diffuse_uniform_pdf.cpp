// Cosine-weighted sampling that reports the uniform-hemisphere density.
#include "renderer/bsdfs/diffuse.h"
#include "renderer/bsdfs/zoo/zoo.h"

namespace wb {
namespace {

class DiffuseUniformPdf : public Diffuse {
public:
    using Diffuse::Diffuse;

    float pdf(const BSDFQuery& rec) const override {
        // BUG: 1 / (2 pi) instead of cos(theta_o) / pi.
        return Diffuse::pdf(rec) > 0.0f ? Inv2Pi : 0.0f;
    }
    BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const override {
        BSDFSample s = Diffuse::sample(rec, u_lobe, u);
        if (s.pdf > 0.0f) s.pdf = pdf(rec);
        return s;
    }
    std::string to_string() const override { return "zoo/diffuse_uniform_pdf"; }
};

}  // namespace

BSDFCatalogEntry zoo_diffuse_uniform_pdf() {
    return make_zoo_entry("diffuse_uniform_pdf", "diffuse",
                          "cosine-weighted diffuse sampling returns the uniform-hemisphere pdf 1/(2 pi)", "chi2",
                          {{"reflectance", Color3f(0.5f, 0.5f, 0.5f)}}, &create_bug<DiffuseUniformPdf>, 30.0f);
}

}  // namespace wb
