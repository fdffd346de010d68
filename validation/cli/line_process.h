// A helper program spoken to line by line: what it is sent goes to its
// standard input, its standard output is read back a line at a time (the
// Mitsuba chi2 timer, which answers each case name with one JSON line).
#pragma once

#include <sys/types.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace wb::cli {

class LineProcess {
public:
    // Starts `command` with /bin/sh, its standard error going to `stderr_file`.
    LineProcess(const std::string& command, const std::filesystem::path& stderr_file);
    // Closes its input and waits for it (finish()) if that was not done.
    ~LineProcess();
    LineProcess(const LineProcess&) = delete;
    LineProcess& operator=(const LineProcess&) = delete;

    // False when the program no longer reads (it has exited).
    bool write_line(const std::string& line);
    // The next line without its newline; nothing once its output has ended.
    std::optional<std::string> read_line();
    // Closes its input, waits for it to exit: its exit code (-1 when it did not exit normally).
    int finish();

private:
    pid_t pid_ = -1;
    FILE* to_child_ = nullptr;
    FILE* from_child_ = nullptr;
    // A write to a program that has exited must fail, not kill the bench.
    struct sigaction previous_sigpipe_ {};
};

}  // namespace wb::cli
