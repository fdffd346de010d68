#include "renderer/bsdfs/catalog.h"

#include "renderer/bsdfs/diffuse.h"

#include <charconv>

namespace wb {
namespace {

template <typename T>
std::unique_ptr<BSDF> make(const SceneNode& node) {
    return std::make_unique<T>(node);
}

BSDFCatalogEntry correct(std::string type, std::string description, std::vector<BSDFParam> defaults,
                         BSDFCatalogEntry::Create create, std::string child_type = {}) {
    BSDFCatalogEntry e;
    e.type = std::move(type);
    e.description = std::move(description);
    e.defaults = std::move(defaults);
    e.create = create;
    e.child_type = std::move(child_type);
    return e;
}

std::vector<BSDFCatalogEntry> build_catalog() {
    const Color3f half(0.5f, 0.5f, 0.5f);
    return {
        correct("diffuse", "Lambertian reflector", {{"reflectance", half}}, &make<Diffuse>),
    };
}

std::optional<float> parse_float(const std::string& text) {
    float value = 0.0f;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return value;
}

}  // namespace

const std::vector<BSDFCatalogEntry>& bsdf_catalog() {
    static const std::vector<BSDFCatalogEntry> catalog = build_catalog();
    return catalog;
}

const BSDFCatalogEntry* find_bsdf_entry(const std::string& type) {
    for (const BSDFCatalogEntry& e : bsdf_catalog())
        if (e.type == type) return &e;
    return nullptr;
}

std::string known_bsdf_types() {
    std::string list;
    for (const BSDFCatalogEntry& e : bsdf_catalog()) {
        if (!list.empty()) list += ", ";
        list += e.type;
    }
    return list;
}

Properties::Value parse_param_value(const std::string& text) {
    if (text == "true") return true;
    if (text == "false") return false;
    if (auto f = parse_float(text)) return *f;
    const size_t c1 = text.find(','), c2 = c1 == std::string::npos ? c1 : text.find(',', c1 + 1);
    if (c2 != std::string::npos && text.find(',', c2 + 1) == std::string::npos) {
        auto r = parse_float(text.substr(0, c1));
        auto g = parse_float(text.substr(c1 + 1, c2 - c1 - 1));
        auto b = parse_float(text.substr(c2 + 1));
        if (r && g && b) return Color3f(*r, *g, *b);
    }
    return text;
}

SceneNode make_bsdf_node(const std::string& type, const std::vector<std::pair<std::string, std::string>>& overrides) {
    const BSDFCatalogEntry* entry = find_bsdf_entry(type);
    if (!entry) throw InputError(fmt::format("unknown bsdf type '{}': expected one of {}", type, known_bsdf_types()));
    SceneNode node;
    node.category = "bsdf";
    node.type = type;
    node.props.set_location({"<parameters>", 0});
    for (const auto& [name, text] : overrides) node.props.set(name, parse_param_value(text));
    for (const BSDFParam& p : entry->defaults)
        if (!node.props.has(p.name)) node.props.set(p.name, p.value);
    if (!entry->child_type.empty())
        node.children.push_back(std::make_shared<SceneNode>(make_bsdf_node(entry->child_type)));
    return node;
}

}  // namespace wb
