// `warpbench render SCENE.xml ...`: renders a scene of either dialect to an
// OpenEXR file and a PNG preview beside it.
#pragma once

#include "validation/cli/command.h"

namespace wb::cli {

Subcommand add_render_command(CLI::App& app);

}  // namespace wb::cli
