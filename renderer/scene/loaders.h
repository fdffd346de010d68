// The two dialect front ends. Each turns an XML document into the
// dialect-free SceneNode tree (scene_node.h), in canonical Mitsuba names.
#pragma once

#include "renderer/scene/scene.h"
#include "renderer/scene/xml_document.h"

namespace wb {

// Mitsuba 3: root <scene version="...">. `defines` override <default> values.
std::shared_ptr<SceneNode> load_mitsuba(const XmlDocument& doc, const SceneDefines& defines);
// Nori: root <scene> without version, or <test>.
std::shared_ptr<SceneNode> load_nori(const XmlDocument& doc);

}  // namespace wb
