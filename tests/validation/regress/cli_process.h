// Running the `warpbench` executable (or another tool) from a test.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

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

// `warpbench arguments...` started in `directory`, stdout and stderr going
// to `log`; returns its pid (or -1).
inline pid_t spawn_warpbench(const std::filesystem::path& directory, const std::vector<std::string>& arguments,
                             const std::filesystem::path& log) {
    const pid_t pid = fork();
    if (pid != 0) return pid;
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    if (chdir(directory.c_str()) != 0) _exit(99);
    std::vector<char*> argv{const_cast<char*>(WARPBENCH_CLI)};
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(WARPBENCH_CLI, argv.data());
    _exit(98);
}

// Polls until `done()` holds or `seconds` pass; returns whether it held.
template <typename Condition>
bool wait_until(Condition&& done, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!done()) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
}

// Sends SIGINT and waits up to `seconds` for the exit; returns the exit
// code, or -1 when it had to be killed or died of a signal.
inline int interrupt_and_wait(pid_t pid, double seconds) {
    kill(pid, SIGINT);
    int status = 0;
    if (!wait_until([&] { return waitpid(pid, &status, WNOHANG) != 0; }, seconds)) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return -1;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A command's exit code with its stdout and stderr kept apart, for tests of
// which stream a line goes to.
struct SplitProcessResult {
    int exit_code = -1;
    std::string out, err;
};

// Runs a shell command line with stdout and stderr going to stdout.txt and
// stderr.txt in `directory` (left there for a failing test to be read).
inline SplitProcessResult run_process_split(const std::string& command, const std::filesystem::path& directory) {
    const std::filesystem::path out = directory / "stdout.txt", err = directory / "stderr.txt";
    const int status = std::system((command + " >" + quoted(out) + " 2>" + quoted(err)).c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

// xmllint against the JUnit subset warpbench writes (validation/report/junit.xsd).
inline ProcessResult validate_junit(const std::filesystem::path& file) {
    return run_process("xmllint --noout --schema '" + std::string(WARPBENCH_SOURCE_DIR) + "/validation/report/junit.xsd' " +
                       quoted(file));
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The small two-sphere scene the regress and bad-input tests render.
inline const std::string SpheresScene = std::string(WARPBENCH_SOURCE_DIR) + "/tests/validation/regress/scenes/spheres.xml";

// A fresh, empty directory for one test.
inline std::filesystem::path fresh_directory(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("warpbench-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace wb::testing
