#include "validation/cli/shell_command.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wb::cli {

std::string shell_quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

ProcessOutput run_shell(const std::string& command, const std::filesystem::path& stderr_file) {
    const std::string full = command + " 2>" + shell_quoted(stderr_file.string());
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

}  // namespace wb::cli
