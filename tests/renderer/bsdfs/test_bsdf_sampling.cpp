// A coarse goodness-of-fit check of BSDF sampling against pdf(): the
// histogram of sampled wo in (phi, cos theta) cells over the whole sphere
// matches the pdf integrated over each cell within 5 sigma, and the pdf
// integrates to the fraction of samples that were not absorbed. (The full
// chi2 engine with adaptive integration lives in validation/; this catches
// gross errors in the renderer's own tests, for smooth lobes.)
#include "bsdf_test_cases.h"

#include <gtest/gtest.h>

using namespace wb;
using namespace wb::test;

namespace {

// Lobes near the poles are thin in z: the cell quadrature is finer in z.
constexpr int ZCells = 10, PhiCells = 20, SubPhi = 12, SubZ = 48, HistogramSamples = 200000;

int cell_of(const Vector3f& w) {
    float phi = std::atan2(w.y(), w.x());
    if (phi < 0.0f) phi += 2.0f * Pi;
    const int i = std::min(PhiCells - 1, int(phi / (2.0f * Pi) * PhiCells));
    const int j = std::clamp(int((w.z() + 1.0f) * 0.5f * ZCells), 0, ZCells - 1);
    return i * ZCells + j;
}

// ∫ pdf over each cell; (phi, z) is equal-area so dω = dphi dz.
std::vector<double> cell_integrals(const BSDF& bsdf, const Vector3f& wi) {
    std::vector<double> p(PhiCells * ZCells, 0.0);
    const double dphi = 2.0 * M_PI / PhiCells, dz = 2.0 / ZCells;
    for (int i = 0; i < PhiCells; ++i)
        for (int j = 0; j < ZCells; ++j) {
            double sum = 0.0;
            for (int a = 0; a < SubPhi; ++a)
                for (int b = 0; b < SubZ; ++b) {
                    const double phi = (i + (a + 0.5) / SubPhi) * dphi;
                    const double z = -1.0 + (j + (b + 0.5) / SubZ) * dz;
                    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
                    const Vector3f wo(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
                    sum += bsdf.pdf(BSDFQuery(wi, wo));
                }
            p[i * ZCells + j] = sum * dphi * dz / (SubPhi * SubZ);
        }
    return p;
}

struct FitResult {
    int bad_cells = 0;
    double pdf_integral = 0.0, valid_fraction = 0.0;
    bool fits() const { return bad_cells == 0 && std::abs(pdf_integral - valid_fraction) <= 0.01; }
};

FitResult fit(const BSDF& bsdf, float theta) {
    const Vector3f wi = incident(theta);
    std::vector<double> observed(PhiCells * ZCells, 0.0);
    int valid = 0;
    for_samples(bsdf, wi, HistogramSamples, [&](const Drawn& d) {
        if (d.s.pdf == 0.0f) return;
        ++valid;
        observed[cell_of(d.rec.wo)] += 1.0;
    }, 99);
    const std::vector<double> p = cell_integrals(bsdf, wi);
    FitResult r;
    r.valid_fraction = double(valid) / HistogramSamples;
    for (size_t k = 0; k < p.size(); ++k) {
        r.pdf_integral += p[k];
        const double expected = p[k] * HistogramSamples;
        const double sigma = std::sqrt(expected) + 3.0;
        if (std::abs(observed[k] - expected) > 5.0 * sigma) ++r.bad_cells;
    }
    return r;
}

}  // namespace

TEST(BSDFSampling, HistogramsMatchPdf) {
    std::vector<BSDFCase> cases = {
        {"diffuse", {}},
        {"microfacet", {{"alpha", "0.3"}}},
    };
    for (const char* dist : {"beckmann", "ggx"})
        for (const char* visible : {"true", "false"}) {
            cases.push_back({"roughconductor", {{"distribution", dist}, {"alpha", "0.4"}, {"sample_visible", visible}}});
            cases.push_back({"roughdielectric",
                             {{"distribution", dist}, {"alpha", "0.4"}, {"sample_visible", visible}, {"int_ior", "1.5"},
                              {"ext_ior", "1"}}});
        }
    for (const BSDFCase& c : cases)
        for (float theta : {20.0f, 70.0f, 140.0f}) {
            const FitResult r = fit(*c.create(), theta);
            EXPECT_TRUE(r.fits()) << c.name() << " theta " << theta << ": " << r.bad_cells << " cells off, pdf integral "
                                  << r.pdf_integral << " for " << r.valid_fraction << " valid";
        }
}

// The same coarse test already sees every zoo bug meant for chi2.
TEST(BSDFSampling, HistogramsCatchTheChi2ZooBugs) {
    for (const auto& entry : bsdf_catalog()) {
        const BSDFCatalogEntry& e = *entry;
        if (!e.zoo || e.caught_by != "chi2") continue;
        EXPECT_FALSE(fit(*create_bsdf(make_bsdf_node(e.type)), e.theta_deg).fits()) << e.type;
    }
}
