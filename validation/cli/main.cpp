#include "validation/cli/commands.h"

int main(int argc, char** argv) {
    CLI::App app{"warpbench: statistical validation of warps, BSDFs and renders"};
    app.require_subcommand(1);
    int exit_code = 0;
    wb::cli::add_chi2_command(app, exit_code);
    wb::cli::add_check_command(app, exit_code);
    CLI11_PARSE(app, argc, argv);
    return exit_code;
}
