// Running the `warpbench` executable (or another tool) from a test.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wb::testing {

struct ProcessResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr
};

inline ProcessResult run_process(const std::string& command) {
    ProcessResult result;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return result;
    std::array<char, 4096> buffer{};
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

inline ProcessResult run_warpbench(const std::string& arguments) {
    return run_process(std::string("'") + WARPBENCH_CLI + "' " + arguments);
}

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// xmllint against the JUnit subset warpbench writes (validation/report/junit.xsd).
inline ProcessResult validate_junit(const std::filesystem::path& file) {
    return run_process("xmllint --noout --schema '" + std::string(WARPBENCH_SOURCE_DIR) + "/validation/report/junit.xsd' " +
                       quoted(file));
}

// A fresh, empty directory for one test.
inline std::filesystem::path fresh_directory(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("warpbench-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace wb::testing
