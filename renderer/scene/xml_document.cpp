#include "renderer/scene/xml_document.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace wb {
namespace {

std::string read_text_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open the scene file for reading");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

XmlDocument::XmlDocument(std::string path) : path_(std::move(path)) {
    const std::string text = read_text_file(path_);
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') line_starts_.push_back(static_cast<std::ptrdiff_t>(i + 1));

    const pugi::xml_parse_result result =
        doc_.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_ws_pcdata_single);
    if (!result)
        throw InputError(path_, line_of_offset(result.offset),
                         fmt::format("malformed XML: {}", result.description()));
    if (!root()) throw InputError(path_, 1, "the file holds no XML element: expected <scene> or <test>");
}

int XmlDocument::line_of_offset(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    const auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    return static_cast<int>(next - line_starts_.begin());
}

int XmlDocument::line_of(const pugi::xml_node& node) const { return line_of_offset(node.offset_debug()); }

void XmlDocument::fail(const pugi::xml_node& node, const std::string& what) const {
    throw InputError(path_, line_of(node), what);
}

std::string XmlDocument::required_attribute(const pugi::xml_node& node, const char* name) const {
    const pugi::xml_attribute attr = node.attribute(name);
    if (!attr) fail(node, fmt::format("<{}> needs the attribute '{}'", node.name(), name));
    return attr.value();
}

}  // namespace wb
