// Helper programs the benchmarks run through the shell (Mitsuba's renders,
// the Python module's row): quoting and capturing their output.
#pragma once

#include <filesystem>
#include <string>

namespace wb::cli {

// POSIX shell single quoting: ' becomes '\''.
std::string shell_quoted(const std::string& s);

struct ProcessOutput {
    int exit_code = -1;  // -1 when it did not exit normally
    std::string out, err;
};

// Runs `command` with /bin/sh, standard error going to `stderr_file` (read back into err).
ProcessOutput run_shell(const std::string& command, const std::filesystem::path& stderr_file);

std::string read_text(const std::filesystem::path& path);
std::string trimmed(std::string s);

}  // namespace wb::cli
