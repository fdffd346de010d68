// What each dialect allows where: which plugin types exist per category and
// which elements may appear inside which. Both loaders check their input
// against a Grammar, so an unknown tag or type is rejected with its line and
// the list of what was expected.
#pragma once

#include "renderer/scene/scene_node.h"
#include "renderer/scene/xml_document.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wb {

enum class PropertyKind;

struct Grammar {
    // Element tag -> property kind, for the property elements of the dialect.
    std::map<std::string, PropertyKind> property_tags;
    // Element tag -> object category ("mesh" -> "shape" in Nori).
    std::map<std::string, std::string> object_tags;
    // Category -> allowed plugin types; an empty list allows any type (BSDFs
    // are parsed generically and checked by the builder).
    std::map<std::string, std::vector<std::string>> plugin_types;
    // Category of the parent -> categories allowed as its children.
    std::map<std::string, std::vector<std::string>> children;

    std::optional<PropertyKind> property_kind(const std::string& tag) const;
    std::optional<std::string> category_of(const std::string& tag) const;
    // Rejects an element that is neither an object nor a property.
    [[noreturn]] void fail_unknown_tag(const XmlDocument& doc, const pugi::xml_node& node) const;
    void check_type(const XmlDocument& doc, const pugi::xml_node& node, const std::string& category,
                    const std::string& type) const;
    void check_child(const XmlDocument& doc, const pugi::xml_node& node, const std::string& parent_category,
                     const std::string& child_category) const;
};

// <plugin filename="lib.so"/>, Warpbench's element of both dialects: the
// library whose BSDFs the scene uses (docs/plugins.md). Directly inside
// <scene>; a node of category "plugin" with the property filename, which the
// builder resolves relative to the scene file and loads first.
std::shared_ptr<SceneNode> parse_plugin_element(const XmlDocument& doc, const pugi::xml_node& node,
                                                const std::string& parent_category);

// "a, b or c"
std::string join_alternatives(const std::vector<std::string>& items);

}  // namespace wb
