#include "validation/cli/mitsuba_run.h"

#include "renderer/image/exr.h"
#include "validation/cli/shell_command.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wb::cli {
namespace {

namespace fs = std::filesystem;

// The script's exit code for "Mitsuba or this variant is not available".
constexpr int ExitUnavailable = 3;

}  // namespace

MitsubaRun run_mitsuba(const MitsubaRequest& request) {
    MitsubaRun run;
    if (!fs::exists(request.script)) {
        run.skipped = fmt::format("the helper script {} does not exist", request.script);
        return run;
    }
    const fs::path dir = fs::temp_directory_path() / fmt::format("wb_bench_mitsuba_{}", ::getpid());
    fs::create_directories(dir);
    const fs::path image = dir / (request.variant + ".exr");
    const std::string command = fmt::format("{} {} {} --variant {} --seconds {} --threads {} --output {}",
                                            shell_quoted(request.python), shell_quoted(request.script), shell_quoted(request.scene),
                                            shell_quoted(request.variant), request.seconds, request.threads,
                                            shell_quoted(image.string()));
    const ProcessOutput output = run_shell(command, dir / "stderr.txt");
    if (output.exit_code == ExitUnavailable || output.exit_code == 127) {
        run.skipped = trimmed(output.exit_code == 127 ? request.python + " not found" : output.err);
        fs::remove_all(dir);
        return run;
    }
    try {
        if (output.exit_code != 0)
            throw std::runtime_error(fmt::format("exit code {}: {}", output.exit_code, trimmed(output.err)));
        const nlohmann::json j = nlohmann::json::parse(output.out);
        run.version = j.at("version").get<std::string>();
        run.jit_seconds = j.at("jit_seconds").get<double>();
        run.render_seconds = j.at("render_seconds").get<double>();
        run.spp = j.at("spp").get<uint64_t>();
        run.samples_per_second = j.at("samples_per_second").get<double>();
        run.image = read_exr(image.string()).image;
    } catch (const std::exception& e) {
        run = MitsubaRun{};
        run.skipped = fmt::format("{} failed: {}", request.script, e.what());
    }
    fs::remove_all(dir);
    return run;
}

}  // namespace wb::cli
