// Values written in scene-file attributes, shared by both dialects: numbers,
// booleans, vectors ("x, y, z", "x y z" or x= y= z=), colours, the typed
// property elements and <transform> blocks. Every parse error names the line
// of its element and what was expected.
#pragma once

#include "renderer/scene/xml_document.h"

namespace wb {

// Comma- and/or whitespace-separated finite numbers.
std::vector<float> parse_float_list(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text);
float parse_float(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text);
int64_t parse_integer(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text);
bool parse_boolean(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text);
// Exactly three numbers.
Vector3f parse_vector3(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text);
// One number (a grey) or three.
Color3f parse_color(const XmlDocument& doc, const pugi::xml_node& node, const std::string& text);

// A 3-vector from the attribute `value` or, failing that, from x= y= z=
// (missing components take `fill`). Throws when neither form is present.
Vector3f read_vector_attributes(const XmlDocument& doc, const pugi::xml_node& node, float fill);

enum class PropertyKind { Boolean, Integer, Float, String, Color, Point, Vector, Transform };

// How <rotate> reads its axis: Nori normalises it; Mitsuba 3 uses it as
// written, so that a non-unit axis also scales (Transform::rotate_unnormalized_axis).
enum class RotateAxis { Normalized, AsWritten };

// The value of a property element of the given kind (its `value` attribute,
// or its children for a transform).
Properties::Value parse_property_value(const XmlDocument& doc, const pugi::xml_node& node, PropertyKind kind,
                                       RotateAxis rotate_axis);

// A <transform> element: translate, scale, rotate, lookat and matrix
// children, each applied after the previous ones (Mitsuba and Nori order).
Transform parse_transform_block(const XmlDocument& doc, const pugi::xml_node& node, RotateAxis rotate_axis);

}  // namespace wb
