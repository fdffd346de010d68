// Nori microfacet whose pdf is evaluated with wi and wo swapped. The
// specular part is symmetric (h.wi = h.wo), the diffuse part cos(theta)/pi
// is not: with a strong diffuse base and oblique wi the error is large.
#include "renderer/bsdfs/nori_microfacet.h"
#include "renderer/bsdfs/zoo/zoo.h"

namespace wb {
namespace {

class MicrofacetPdfSwapped : public NoriMicrofacet {
public:
    using NoriMicrofacet::NoriMicrofacet;

    // sample() computes its pdf and weight through this override as well.
    float pdf(const BSDFQuery& rec) const override {
        // BUG: pdf(wo -> wi) instead of pdf(wi -> wo).
        BSDFQuery swapped = rec;
        std::swap(swapped.wi, swapped.wo);
        return NoriMicrofacet::pdf(swapped);
    }
    std::string to_string() const override { return "zoo/microfacet_pdf_swapped"; }
};

}  // namespace

BSDFCatalogEntry zoo_microfacet_pdf_swapped() {
    return make_zoo_entry("microfacet_pdf_swapped", "microfacet", "microfacet pdf evaluated with wi and wo swapped", "chi2",
                          {{"alpha", 0.2f}, {"kd", Color3f(0.6f, 0.6f, 0.6f)}}, &create_bug<MicrofacetPdfSwapped>, 70.0f);
}

}  // namespace wb
