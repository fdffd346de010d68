// The headless `warpbench` executable: a thin list of subcommands, each in
// its own file.
#include "validation/cli/bench_command.h"
#include "validation/cli/check_command.h"
#include "validation/cli/chi2_command.h"
#include "validation/cli/command.h"
#include "validation/cli/diff_command.h"
#include "validation/cli/merge_command.h"
#include "validation/cli/regress_command.h"
#include "validation/cli/render_command.h"
#include "validation/cli/test_command.h"

#include <vector>

int main(int argc, char** argv) {
    using namespace wb::cli;
    CLI::App app{"warpbench: statistical validation of warps, BSDFs and renders"};
    app.require_subcommand(1);
    const std::vector<Subcommand> commands{
        add_render_command(app),
        add_chi2_command(app),
        add_check_command(app),
        add_test_command(app),
        add_bench_command(app),
        add_regress_command(app),
        add_diff_command(app),
        add_merge_command(app),
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help prints and succeeds; usage errors are bad input.
        const int code = app.exit(e);
        return code == 0 ? ExitOk : ExitInputError;
    }
    for (const Subcommand& command : commands)
        if (command.app->parsed()) return run_reporting_errors(command);
    return ExitOk;
}
