#include "validation/cli/plugin_option.h"

#include "validation/checks/plugin_suite.h"

namespace wb::cli {

void add_plugin_option(CLI::App* command, std::vector<std::string>& libraries) {
    command->add_option("--plugin", libraries,
                        "load the BSDFs and warps of this plugin library (repeatable; docs/plugins.md)");
}

void load_plugins(const std::vector<std::string>& libraries) {
    for (const std::string& path : libraries) checks::load_plugin_for_checks(path);
}

}  // namespace wb::cli
