// Dialect detection: <scene version="..."> is Mitsuba 3; <scene> without a
// version, or <test>, is Nori.
#include "renderer/scene/loaders.h"

namespace wb {

std::shared_ptr<SceneNode> parse_scene_file(const std::string& path, const SceneDefines& defines) {
    const XmlDocument doc(path);
    const pugi::xml_node root = doc.root();
    const std::string tag = root.name();
    if (tag == "scene" && root.attribute("version")) return load_mitsuba(doc, defines);
    if (tag == "scene" || tag == "test") {
        if (!defines.empty())
            warn("{}: -D definitions are ignored: Nori scene files have no <default> parameters", path);
        return load_nori(doc);
    }
    doc.fail(root, fmt::format("unknown root element <{}>: expected <scene version=\"...\"> (Mitsuba 3), "
                               "<scene> or <test> (Nori)", tag));
}

}  // namespace wb
