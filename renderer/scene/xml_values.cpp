#include "renderer/scene/xml_values.h"

#include "renderer/core/frame.h"

#include <Eigen/LU>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace wb {
namespace {

bool is_separator(char c) { return c == ',' || std::isspace(static_cast<unsigned char>(c)); }

[[noreturn]] void fail_number(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text,
                              const char* expected) {
    doc.fail(node, fmt::format("cannot parse '{}' in <{}>: expected {}", text, node.name(), expected));
}

Transform parse_translate(const XmlDocument& doc, const pugi::xml_node& node) {
    return Transform::translate(read_vector_attributes(doc, node, 0.0f));
}

Transform parse_scale(const XmlDocument& doc, const pugi::xml_node& node) {
    Vector3f s;
    if (const pugi::xml_attribute value = node.attribute("value")) {
        const std::vector<float> v = parse_float_list(doc, node, value.value());
        if (v.size() == 1) s = Vector3f::Constant(v[0]);
        else if (v.size() == 3) s = Vector3f(v[0], v[1], v[2]);
        else fail_number(doc, node, value.value(), "one scale factor or three");
    } else {
        s = read_vector_attributes(doc, node, 1.0f);
    }
    if ((s.array() == 0.0f).any()) doc.fail(node, "<scale> factors must be non-zero (the transform must be invertible)");
    return Transform::scale(s);
}

Transform parse_rotate(const XmlDocument& doc, const pugi::xml_node& node, RotateAxis rotate_axis) {
    // Nori writes axis="x, y, z"; Mitsuba value="x, y, z" or x= y= z=.
    const pugi::xml_attribute axis_attr = node.attribute("axis");
    const Vector3f axis = axis_attr ? parse_vector3(doc, node, axis_attr.value()) : read_vector_attributes(doc, node, 0.0f);
    if (axis.norm() == 0.0f) doc.fail(node, "<rotate> needs a non-zero axis");
    const float angle = parse_float(doc, node, doc.required_attribute(node, "angle"));
    return rotate_axis == RotateAxis::AsWritten ? Transform::rotate_unnormalized_axis(axis, angle)
                                                : Transform::rotate(axis, angle);
}

Transform parse_lookat(const XmlDocument& doc, const pugi::xml_node& node) {
    const Point3f origin = parse_vector3(doc, node, doc.required_attribute(node, "origin"));
    const Point3f target = parse_vector3(doc, node, doc.required_attribute(node, "target"));
    const Vector3f dir = target - origin;
    if (dir.norm() == 0.0f) doc.fail(node, "<lookat> needs a target different from its origin");
    Vector3f up = Vector3f::Zero();
    if (const pugi::xml_attribute up_attr = node.attribute("up")) up = parse_vector3(doc, node, up_attr.value());
    // Mitsuba picks any perpendicular up vector when none is given.
    if (up.norm() == 0.0f) up = Frame(dir.normalized()).s;
    if (up.normalized().cross(dir.normalized()).norm() < 1e-6f)
        doc.fail(node, "<lookat> needs an 'up' vector that is not parallel to the viewing direction");
    return Transform::look_at(origin, target, up);
}

Transform parse_matrix(const XmlDocument& doc, const pugi::xml_node& node) {
    const std::string text = doc.required_attribute(node, "value");
    const std::vector<float> v = parse_float_list(doc, node, text);
    Matrix4f m = Matrix4f::Identity();
    if (v.size() == 16) {
        for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = v[i];
    } else if (v.size() == 9) {
        for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = v[i];
    } else {
        fail_number(doc, node, text, "16 numbers (a 4x4 matrix, row-major) or 9 (3x3)");
    }
    Eigen::FullPivLU<Matrix4f> lu(m);
    if (!lu.isInvertible()) doc.fail(node, "<matrix> must be invertible");
    return Transform(m, lu.inverse());
}

}  // namespace

std::vector<float> parse_float_list(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text) {
    std::vector<float> values;
    const char* p = text.c_str();
    while (true) {
        while (*p && is_separator(*p)) ++p;
        if (!*p) break;
        char* end = nullptr;
        errno = 0;
        const float v = std::strtof(p, &end);
        if (end == p || (*end && !is_separator(*end)) || std::isnan(v) || errno == ERANGE)
            fail_number(doc, node, text, "numbers separated by commas or spaces");
        values.push_back(v);
        p = end;
    }
    return values;
}

float parse_float(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text) {
    const std::vector<float> v = parse_float_list(doc, node, text);
    if (v.size() != 1) fail_number(doc, node, text, "one number");
    return v[0];
}

int64_t parse_integer(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(begin, &end, 10);
    while (*end && std::isspace(static_cast<unsigned char>(*end))) ++end;
    if (end == begin || *end || errno == ERANGE) fail_number(doc, node, text, "an integer");
    return v;
}

bool parse_boolean(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text) {
    if (strcasecmp(text.c_str(), "true") == 0) return true;
    if (strcasecmp(text.c_str(), "false") == 0) return false;
    fail_number(doc, node, text, "true or false");
}

Vector3f parse_vector3(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text) {
    const std::vector<float> v = parse_float_list(doc, node, text);
    if (v.size() != 3) fail_number(doc, node, text, "three numbers");
    return {v[0], v[1], v[2]};
}

Color3f parse_color(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text) {
    const std::vector<float> v = parse_float_list(doc, node, text);
    if (v.size() == 1) return Color3f::Constant(v[0]);
    if (v.size() == 3) return {v[0], v[1], v[2]};
    fail_number(doc, node, text, "three numbers (r, g, b) or one (a grey)");
}

Vector3f read_vector_attributes(const XmlDocument& doc, const pugi::xml_node& node, float fill) {
    if (const pugi::xml_attribute value = node.attribute("value")) return parse_vector3(doc, node, value.value());
    Vector3f v = Vector3f::Constant(fill);
    bool any = false;
    for (int i = 0; i < 3; ++i) {
        static constexpr const char* names[] = {"x", "y", "z"};
        if (const pugi::xml_attribute a = node.attribute(names[i])) {
            v[i] = parse_float(doc, node, a.value());
            any = true;
        }
    }
    if (!any) doc.fail(node, fmt::format("<{}> needs value=\"x, y, z\" or x=, y=, z= attributes", node.name()));
    return v;
}

Properties::Value parse_property_value(const XmlDocument& doc, const pugi::xml_node& node, PropertyKind kind,
                                       RotateAxis rotate_axis) {
    switch (kind) {
        case PropertyKind::Transform: return parse_transform_block(doc, node, rotate_axis);
        case PropertyKind::Point:
        case PropertyKind::Vector: return read_vector_attributes(doc, node, 0.0f);
        default: break;
    }
    const std::string value = doc.required_attribute(node, "value");
    switch (kind) {
        case PropertyKind::Boolean: return parse_boolean(doc, node, value);
        case PropertyKind::Integer: return parse_integer(doc, node, value);
        case PropertyKind::Float: return parse_float(doc, node, value);
        case PropertyKind::Color: return parse_color(doc, node, value);
        default: return value;
    }
}

Transform parse_transform_block(const XmlDocument& doc, const pugi::xml_node& node, RotateAxis rotate_axis) {
    using Parser = Transform (*)(const XmlDocument&, const pugi::xml_node&);
    static const std::pair<const char*, Parser> parsers[] = {
        {"translate", parse_translate}, {"scale", parse_scale}, {"lookat", parse_lookat}, {"matrix", parse_matrix},
    };
    Transform result;
    for (const pugi::xml_node& element : node.children()) {
        if (element.type() != pugi::node_element) continue;
        if (std::strcmp(element.name(), "rotate") == 0) {
            result = result.then(parse_rotate(doc, element, rotate_axis));
            continue;
        }
        Parser parser = nullptr;
        for (const auto& [name, p] : parsers)
            if (std::strcmp(element.name(), name) == 0) parser = p;
        if (!parser)
            doc.fail(element, fmt::format("unknown transform element <{}>: expected translate, scale, rotate, "
                                          "lookat or matrix", element.name()));
        result = result.then(parser(doc, element));
    }
    return result;
}

}  // namespace wb
