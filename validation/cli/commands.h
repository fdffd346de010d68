// Subcommands of `warpbench`. Each add_* function registers its subcommand on
// the app; when it runs, its callback stores the process exit code.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace wb::cli {

// Runs fn, turning input errors into a message on stderr and exit code 2.
int run_guarded(const std::function<int()>& fn);

void add_chi2_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);

}  // namespace wb::cli
