// Runs warpbench-gui --screenshot under Xvfb (never on a real display) and
// loads the PNG and the panel rectangles it reports.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace wb::test {

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
};

struct Screenshot {
    int exit_code = -1;
    std::string output;  // stdout + stderr of the run
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;  // rows from the top
    nlohmann::json regions;

    bool loaded() const { return !rgb.empty(); }
    Rect region(const std::string& name) const;
    // Per-channel variance of the pixel values (0..255) inside `r`, averaged.
    double variance(const Rect& r) const;
    double variance() const { return variance({0, 0, width, height}); }
    // Mean RGB inside `r`.
    std::array<double, 3> mean_color(const Rect& r) const;
    // Mean absolute difference of corresponding pixels of two same-size rects.
    double mean_abs_difference(const Rect& a, const Rect& b) const;
};

struct CommandResult {
    int exit_code = -1;
    std::string output;  // stdout + stderr
};
// Runs a shell command, capturing its output.
CommandResult run_command(const std::string& command);

// `arguments` are appended after --screenshot/--regions; `name` names the
// files in the test's temporary directory.
Screenshot take_screenshot(const std::string& name, const std::string& arguments);

}  // namespace wb::test
