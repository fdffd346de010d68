#include "validation/cli/mitsuba_run.h"

#include "renderer/image/exr.h"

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

// POSIX shell single quoting: ' becomes '\''.
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct ProcessOutput {
    int exit_code = -1;
    std::string out, err;
};

ProcessOutput run_shell(const std::string& command, const fs::path& stderr_file) {
    const std::string full = command + " 2>" + quoted(stderr_file.string());
    FILE* pipe = ::popen(full.c_str(), "r");
    if (!pipe) throw std::runtime_error(fmt::format("cannot start: {}", command));
    ProcessOutput output;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.out.append(buffer, n);
    const int status = ::pclose(pipe);
    output.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    output.err = read_text(stderr_file);
    return output;
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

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
                                            quoted(request.python), quoted(request.script), quoted(request.scene),
                                            quoted(request.variant), request.seconds, request.threads,
                                            quoted(image.string()));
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
