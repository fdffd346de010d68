#include "validation/cli/line_process.h"

#include "validation/cli/shell_command.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

namespace wb::cli {

LineProcess::LineProcess(const std::string& command, const std::filesystem::path& stderr_file) {
    int input[2], output[2];
    if (::pipe(input) != 0 || ::pipe(output) != 0) throw std::runtime_error(fmt::format("cannot start: {}", command));
    const std::string full = command + " 2>" + shell_quoted(stderr_file.string());
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error(fmt::format("cannot start: {}", command));
    if (pid_ == 0) {
        ::dup2(input[0], STDIN_FILENO);
        ::dup2(output[1], STDOUT_FILENO);
        for (int fd : {input[0], input[1], output[0], output[1]}) ::close(fd);
        ::execl("/bin/sh", "sh", "-c", full.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(input[0]);
    ::close(output[1]);
    to_child_ = ::fdopen(input[1], "w");
    from_child_ = ::fdopen(output[0], "r");
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ignore, &previous_sigpipe_);
}

LineProcess::~LineProcess() {
    if (pid_ > 0) finish();
}

bool LineProcess::write_line(const std::string& line) {
    return to_child_ && std::fputs((line + "\n").c_str(), to_child_) >= 0 && std::fflush(to_child_) == 0;
}

std::optional<std::string> LineProcess::read_line() {
    if (!from_child_) return std::nullopt;
    std::string line;
    for (int c; (c = std::fgetc(from_child_)) != EOF;) {
        if (c == '\n') return line;
        line += char(c);
    }
    if (line.empty()) return std::nullopt;
    return line;
}

int LineProcess::finish() {
    if (to_child_) std::fclose(to_child_);
    to_child_ = nullptr;
    if (from_child_) std::fclose(from_child_);
    from_child_ = nullptr;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    ::sigaction(SIGPIPE, &previous_sigpipe_, nullptr);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace wb::cli
