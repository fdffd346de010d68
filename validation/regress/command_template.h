// The command line of an external renderer, as a template:
//   'myrender --spp {spp} --seed {seed} -o {out} {scene}'
// Words are split as a POSIX shell splits them (blanks; '...' and "..."
// quote, a backslash escapes the next character), but no shell runs: each
// placeholder is replaced inside its word, so a path with spaces stays one
// argument. Placeholders: {scene} (the case's private scene copy), {out}
// (the EXR to write), {spp}, {seed}, {threads}, {width}, {height}; {{ and }}
// are literal braces.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wb::regress {

struct TemplateValues {
    std::string scene, out;
    uint32_t spp = 0;
    uint64_t seed = 0;
    int threads = 0, width = 0, height = 0;
};

class CommandTemplate {
public:
    // Throws InputError for unbalanced quotes, an unknown placeholder, an
    // empty command, or a template without {out} (where would the image go?).
    explicit CommandTemplate(std::string text, bool requires_out = true);

    const std::string& text() const { return text_; }
    // argv with the placeholders filled in.
    std::vector<std::string> expand(const TemplateValues& values) const;

private:
    std::string text_;
    std::vector<std::string> words_;
};

// argv as one line a shell would read back the same (for reports and logs).
std::string shell_line(const std::vector<std::string>& argv);

}  // namespace wb::regress
