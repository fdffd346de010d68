// `--plugin LIB` on the commands that load user code (chi2, render,
// regress): each library is loaded and its objects registered before the
// command runs, so that they are found by name like built-ins.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace wb::cli {

void add_plugin_option(CLI::App* command, std::vector<std::string>& libraries);
// Loads each library (an InputError names a bad one and why).
void load_plugins(const std::vector<std::string>& libraries);

}  // namespace wb::cli
