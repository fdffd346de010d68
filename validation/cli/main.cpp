#include <CLI/CLI.hpp>
#include <cstdio>

int main(int argc, char** argv) {
    CLI::App app{"warpbench: statistical validation of warps, BSDFs and renders"};
    app.require_subcommand(1);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
