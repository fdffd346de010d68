// The bug zoo: deliberately wrong BSDFs, each the correct implementation
// with one classic mistake injected (a subclass overriding one step), so the
// validation suite can show that it catches them. Created by create_bsdf()
// as "zoo/<name>"; never use them for rendering.
#pragma once

#include "renderer/bsdfs/catalog.h"

#include <vector>

namespace wb {

BSDFCatalogEntry zoo_diffuse_uniform_pdf();
BSDFCatalogEntry zoo_diffuse_weight_missing_cosine();
BSDFCatalogEntry zoo_microfacet_pdf_swapped();
BSDFCatalogEntry zoo_microfacet_fresnel_wo_n();
BSDFCatalogEntry zoo_visible_pdf_missing_d();
BSDFCatalogEntry zoo_ggx_alpha_squared();
BSDFCatalogEntry zoo_roughdielectric_jacobian_missing_eta2();
BSDFCatalogEntry zoo_roughdielectric_eta_not_flipped();
BSDFCatalogEntry zoo_roughdielectric_half_vector_not_flipped();

// All of the above, in this order.
std::vector<BSDFCatalogEntry> zoo_catalog();

// The factory of every zoo entry: a bug is built from the scene node like the
// correct BSDF it derives from.
template <class Bug>
std::unique_ptr<BSDF> create_bug(const SceneNode& node) {
    return std::make_unique<Bug>(node);
}

// Builds a zoo entry; the description is the bug.
BSDFCatalogEntry make_zoo_entry(std::string name, std::string base_type, std::string bug, std::string caught_by,
                                std::vector<BSDFParam> defaults, BSDFCatalogEntry::Create create,
                                float theta_deg);

}  // namespace wb
