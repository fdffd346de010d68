#include "validation/regress/references.h"

#include "renderer/image/atomic_file.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace wb::regress {

namespace fs = std::filesystem;

std::string sidecar_path(const std::string& reference) { return fs::path(reference).replace_extension(".json").string(); }

ExrFile load_reference(const SuiteCase& c) {
    const std::string& path = *c.reference;
    if (!fs::exists(path))
        throw MissingReference(path, 0,
                               fmt::format("reference of case '{}' is missing (create it with "
                                           "`warpbench regress --update-references --only '^{}$'`)",
                                           c.name, c.name));
    return read_exr(path);
}

void write_reference(const SuiteCase& c, const RenderResult& result) {
    const std::string& path = *c.reference;
    fs::create_directories(fs::path(path).parent_path());
    RenderAttributes attributes;
    attributes.spp = int(result.spp);
    attributes.seconds = float(result.seconds);
    attributes.seed = c.reference_render.seed;
    if (!c.reference_render.integrator.empty()) attributes.integrator = c.reference_render.integrator;
    write_exr(path, result.image, attributes);

    const nlohmann::json sidecar{{"case", c.name},
                                 {"scene", fs::path(c.scene).filename().string()},
                                 {"integrator", c.reference_render.integrator},
                                 {"spp", result.spp},
                                 {"seed", c.reference_render.seed},
                                 {"seconds", result.seconds},
                                 {"width", result.image.width()},
                                 {"height", result.image.height()},
                                 {"channels", result.image.channels()},
                                 {"written_by", "warpbench regress --update-references"}};
    write_text_file(sidecar_path(path), sidecar.dump(2) + "\n");
}

}  // namespace wb::regress
