// A scene file read into a pugixml DOM, remembering where each line starts so
// that errors can name the line of any element (pugixml only reports byte
// offsets). Shared by the Mitsuba and Nori loaders.
#pragma once

#include "renderer/scene/properties.h"

#include <pugixml.hpp>

#include <string>
#include <vector>

namespace wb {

class XmlDocument {
public:
    // Reads and parses `path`; malformed XML is an InputError with its line.
    explicit XmlDocument(std::string path);
    XmlDocument(const XmlDocument&) = delete;
    XmlDocument& operator=(const XmlDocument&) = delete;

    const std::string& path() const { return path_; }
    pugi::xml_node root() const { return doc_.document_element(); }

    int line_of(const pugi::xml_node& node) const;
    SourceLocation where(const pugi::xml_node& node) const { return {path_, line_of(node)}; }
    [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;

    // An attribute that must be present.
    std::string required_attribute(const pugi::xml_node& node, const char* name) const;

private:
    int line_of_offset(std::ptrdiff_t offset) const;

    std::string path_;
    std::vector<std::ptrdiff_t> line_starts_;
    pugi::xml_document doc_;
};

}  // namespace wb
