#include "renderer/scene/xml_grammar.h"

#include <algorithm>

namespace wb {

std::string join_alternatives(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += (i + 1 == items.size()) ? " or " : ", ";
        out += items[i];
    }
    return out.empty() ? "nothing" : out;
}

std::optional<PropertyKind> Grammar::property_kind(const std::string& tag) const {
    const auto it = property_tags.find(tag);
    if (it == property_tags.end()) return std::nullopt;
    return it->second;
}

std::optional<std::string> Grammar::category_of(const std::string& tag) const {
    const auto it = object_tags.find(tag);
    if (it == object_tags.end()) return std::nullopt;
    return it->second;
}

void Grammar::fail_unknown_tag(const XmlDocument& doc, const pugi::xml_node& node) const {
    // A texture stands for a parameter's value: name that parameter.
    if (std::string(node.name()) == "texture") {
        const std::string parameter = node.attribute("name").as_string();
        doc.fail(node, fmt::format("<texture{}> is not supported: parameter '{}' of <{} type=\"{}\"> must be a constant "
                                   "(<rgb> or <float>)",
                                   node.attribute("type") ? fmt::format(" type=\"{}\"", node.attribute("type").as_string()) : "",
                                   parameter.empty() ? "?" : parameter, node.parent().name(),
                                   node.parent().attribute("type").as_string()));
    }
    std::vector<std::string> objects, properties;
    for (const auto& [tag, category] : object_tags) objects.push_back("<" + tag + ">");
    for (const auto& [tag, kind] : property_tags) properties.push_back("<" + tag + ">");
    doc.fail(node, fmt::format("unknown element <{}>: expected an object ({}) or a property ({})", node.name(),
                               join_alternatives(objects), join_alternatives(properties)));
}

void Grammar::check_type(const XmlDocument& doc, const pugi::xml_node& node, const std::string& category,
                         const std::string& type) const {
    const auto it = plugin_types.find(category);
    const std::vector<std::string> none;
    const std::vector<std::string>& allowed = it == plugin_types.end() ? none : it->second;
    if (it != plugin_types.end() && allowed.empty()) return;
    if (std::find(allowed.begin(), allowed.end(), type) == allowed.end())
        doc.fail(node, fmt::format("unknown <{}> type '{}': expected {}", node.name(), type, join_alternatives(allowed)));
}

void Grammar::check_child(const XmlDocument& doc, const pugi::xml_node& node, const std::string& parent_category,
                          const std::string& child_category) const {
    const auto it = children.find(parent_category);
    const std::vector<std::string> none;
    const std::vector<std::string>& allowed = it == children.end() ? none : it->second;
    if (std::find(allowed.begin(), allowed.end(), child_category) != allowed.end()) return;
    std::vector<std::string> tags;
    for (const std::string& category : allowed)
        for (const auto& [tag, c] : object_tags)
            if (c == category) tags.push_back("<" + tag + ">");
    doc.fail(node, fmt::format("<{}> is not allowed inside <{}>: expected {} or a property", node.name(),
                               node.parent().name(), join_alternatives(tags)));
}

std::shared_ptr<SceneNode> parse_plugin_element(const XmlDocument& doc, const pugi::xml_node& node,
                                                const std::string& parent_category) {
    if (parent_category != "scene") doc.fail(node, "<plugin> belongs directly inside <scene>");
    auto plugin = std::make_shared<SceneNode>();
    plugin->category = "plugin";
    plugin->props.set_location(doc.where(node));
    plugin->props.set("filename", doc.required_attribute(node, "filename"), doc.where(node));
    return plugin;
}

}  // namespace wb
