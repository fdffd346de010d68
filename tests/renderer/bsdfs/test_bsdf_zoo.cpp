// The zoo variants really are wrong, and wrong where their catalogue entry
// says: each differs from its correct base BSDF, and the consistency-class
// bugs fail the consistency property they are meant to break.
#include "bsdf_test_cases.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::test;

namespace {

std::vector<const BSDFCatalogEntry*> zoo_entries() {
    std::vector<const BSDFCatalogEntry*> out;
    for (const auto& e : bsdf_catalog())
        if (e->zoo) out.push_back(e.get());
    return out;
}

std::unique_ptr<BSDF> create_with_defaults_of(const std::string& type, const BSDFCatalogEntry& entry) {
    SceneNode node = make_bsdf_node(type);
    node.props = Properties({"<zoo>", 0});
    for (const BSDFParam& p : entry.defaults) node.props.set(p.name, p.value);
    return create_bsdf(node);
}

bool differs(float a, float b) { return relative_difference(a, b) > 1e-2f; }
bool differs(const Color3f& a, const Color3f& b) { return relative_difference(a, b) > 1e-2f; }

}  // namespace

TEST(BSDFZoo, EveryVariantDiffersFromItsBase) {
    const auto entries = zoo_entries();
    ASSERT_GE(entries.size(), 9u);
    for (const BSDFCatalogEntry* e : entries) {
        ASSERT_NE(find_bsdf_entry(e->base_type), nullptr) << e->type;
        const auto wrong = create_with_defaults_of(e->type, *e);
        const auto right = create_with_defaults_of(e->base_type, *e);
        const Vector3f wi = incident(e->theta_deg);
        int compared = 0, different = 0;
        PCG32 rng(5, 6);
        for (int i = 0; i < 2000; ++i) {
            const float u_lobe = rng.next_float();
            const Point2f u(rng.next_float(), rng.next_float());
            BSDFQuery rw(wi), rr(wi);
            const BSDFSample sw = wrong->sample(rw, u_lobe, u);
            const BSDFSample sr = right->sample(rr, u_lobe, u);
            if (sr.pdf == 0.0f) continue;
            ++compared;
            const BSDFQuery reverse(rr.wo, rr.wi);
            if (differs(sw.pdf, sr.pdf) || differs(sw.weight, sr.weight) || !rw.wo.isApprox(rr.wo, 1e-4f) ||
                differs(wrong->pdf(rr), right->pdf(rr)) || differs(wrong->eval(reverse), right->eval(reverse)))
                ++different;
        }
        EXPECT_GT(compared, 500) << e->type;
        EXPECT_GT(different, compared / 20) << e->type << ": " << e->bug;
    }
}

TEST(BSDFZoo, WeightMissingCosineBreaksWeightConsistency) {
    const auto bsdf = create_bsdf(make_bsdf_node("zoo/diffuse_weight_missing_cosine"));
    int broken = 0;
    for_samples(*bsdf, incident(30.0f), 200, [&](const Drawn& d) {
        const Color3f expected = bsdf->eval(d.rec) * std::abs(d.rec.wo.z()) / d.s.pdf;
        if (relative_difference(expected, d.s.weight) > 1e-2f) ++broken;
    });
    EXPECT_GT(broken, 190);
}

TEST(BSDFZoo, FresnelWithWoNBreaksReciprocity) {
    const auto bsdf = create_bsdf(make_bsdf_node("zoo/microfacet_fresnel_wo_n"));
    const auto correct = create_bsdf(make_bsdf_node("microfacet", {{"alpha", "0.3"}, {"kd", "0"}}));
    int broken = 0, correct_broken = 0;
    for_samples(*bsdf, incident(75.0f), 500, [&](const Drawn& d) {
        if (d.s.pdf == 0.0f) return;
        const BSDFQuery reverse(d.rec.wo, d.rec.wi);
        if (relative_difference(bsdf->eval(d.rec), bsdf->eval(reverse)) > 1e-2f) ++broken;
        if (relative_difference(correct->eval(d.rec), correct->eval(reverse)) > 1e-3f) ++correct_broken;
    });
    EXPECT_GT(broken, 250);
    EXPECT_EQ(correct_broken, 0);
}

TEST(BSDFZoo, DiffuseUniformPdfReportsTheUniformDensity) {
    const auto bsdf = create_bsdf(make_bsdf_node("zoo/diffuse_uniform_pdf"));
    for_samples(*bsdf, incident(10.0f), 50, [&](const Drawn& d) {
        EXPECT_FLOAT_EQ(d.s.pdf, Inv2Pi);
        EXPECT_FLOAT_EQ(bsdf->pdf(d.rec), Inv2Pi);
    });
}
