#include "renderer/integrators/integrator.h"

#include "renderer/integrators/integrators.h"

#include <fmt/ranges.h>

#include <array>
#include <utility>

namespace wb {
namespace {

using IntegratorMaker = std::unique_ptr<Integrator> (*)(const Properties&);

// Canonical name -> constructor. A new integrator is one line here (and one
// declaration in integrators.h).
constexpr std::array<std::pair<const char*, IntegratorMaker>, 10> integrator_types{{
    {"normals", make_normals_integrator},
    {"depth", make_depth_integrator},
    {"simple", make_simple_integrator},
    {"ao", make_ao_integrator},
    {"whitted", make_whitted_integrator},
    {"path_mats", make_path_mats_integrator},
    {"path_ems", make_path_ems_integrator},
    {"path_mis", make_path_mis_integrator},
    {"direct", make_direct_integrator},
    {"path", make_mitsuba_path_integrator},
}};

IntegratorMaker find_integrator(const std::string& type) {
    for (const auto& [name, make] : integrator_types)
        if (type == name) return make;
    return nullptr;
}

std::unique_ptr<Integrator> make_typed(IntegratorMaker make, const std::string& type, const Properties& props) {
    std::unique_ptr<Integrator> integrator = make(props);
    integrator->set_type(type);
    return integrator;
}

std::string unknown_integrator_message(const std::string& type) {
    return fmt::format("unknown integrator type '{}' (known: {})", type, fmt::join(integrator_names(), ", "));
}

}  // namespace

std::vector<std::string> integrator_names() {
    std::vector<std::string> names;
    for (const auto& [name, make] : integrator_types) names.emplace_back(name);
    return names;
}

std::unique_ptr<Integrator> create_integrator(const SceneNode& node) {
    if (const IntegratorMaker make = find_integrator(node.type)) return make_typed(make, node.type, node.props);
    node.fail(unknown_integrator_message(node.type));
}

std::unique_ptr<Integrator> create_integrator(const std::string& name) {
    if (const IntegratorMaker make = find_integrator(name)) return make_typed(make, name, Properties{});
    throw InputError(unknown_integrator_message(name));
}

}  // namespace wb
