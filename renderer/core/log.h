// Warnings and errors. Warnings go to stderr (and can be captured by tests);
// errors are exceptions carrying where they came from so the CLI can print
// "file:line: what was expected" and exit with code 2.
#pragma once

#include <fmt/format.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace wb {

// Raised for bad user input: scene files, parameters, images, suites.
class InputError : public std::runtime_error {
public:
    InputError(std::string file, int line, const std::string& what)
        : std::runtime_error(format_message(file, line, what)), file_(std::move(file)), line_(line) {}
    explicit InputError(const std::string& what) : InputError("", 0, what) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }

private:
    static std::string format_message(const std::string& file, int line, const std::string& what) {
        if (file.empty()) return what;
        if (line <= 0) return fmt::format("{}: {}", file, what);
        return fmt::format("{}:{}: {}", file, line, what);
    }
    std::string file_;
    int line_;
};

// Where warnings go; tests replace it to capture them.
using WarningSink = std::function<void(const std::string&)>;
void set_warning_sink(WarningSink sink);
void warn(const std::string& message);

template <typename... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
    warn(fmt::format(f, std::forward<Args>(args)...));
}

}  // namespace wb
