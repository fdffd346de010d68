#include "validation/cli/bench_python.h"

#include "validation/cli/shell_command.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <filesystem>

namespace wb::cli {

void print_python_bench_row(int repeats) {
#ifndef WARPBENCH_PYTHON_EXECUTABLE
    (void)repeats;
    fmt::print("  python: skipped (this build has no Python module: WARPBENCH_PYTHON=OFF)\n");
#else
    namespace fs = std::filesystem;
    const fs::path err = fs::temp_directory_path() / fmt::format("wb_bench_python_{}.txt", ::getpid());
    const std::string command =
        fmt::format("PYTHONPATH={} {} {} --repeats {}", shell_quoted(WARPBENCH_PYTHON_PATH),
                    shell_quoted(WARPBENCH_PYTHON_EXECUTABLE), shell_quoted(WARPBENCH_PYTHON_BENCH_SCRIPT), repeats);
    const ProcessOutput output = run_shell(command, err);
    fs::remove(err);
    try {
        if (output.exit_code != 0) throw std::runtime_error(trimmed(output.err));
        const nlohmann::json r = nlohmann::json::parse(output.out);
        fmt::print("  {:<62} {:6.3f} {:6.3f}   {:6.3f} {:6.3f} {:>9}\n", r.at("name").get<std::string>(),
                   r.at("wall").get<double>(), r.at("cpu").get<double>(), r.at("sampling").get<double>(),
                   r.at("integration").get<double>(), r.at("pdf_evaluations").get<uint64_t>());
    } catch (const std::exception& e) {
        fmt::print("  python: skipped ({} failed: {})\n", WARPBENCH_PYTHON_BENCH_SCRIPT, e.what());
    }
#endif
}

}  // namespace wb::cli
