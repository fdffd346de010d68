// Screenshots for --screenshot and the GUI tests.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace wb::gui {

// Reads the current BACK buffer (call before glfwSwapBuffers: under Xvfb the
// front buffer reads back white) and writes it as PNG via a temporary file
// and rename. Throws std::runtime_error when writing fails.
void write_back_buffer_png(const std::string& path, int width, int height);

// Named screen rectangles (in window pixels, origin top left) that views
// report while drawing, so tests can find the observed/expected panels and
// the verdict banner in a screenshot. Cleared at the start of every frame.
class Regions {
public:
    static Regions& instance();
    void clear() { regions_ = nlohmann::json::object(); }
    void add(const std::string& name, float x, float y, float width, float height);
    void add_value(const std::string& name, const nlohmann::json& value) { regions_[name] = value; }
    void write(const std::string& path) const;

private:
    nlohmann::json regions_ = nlohmann::json::object();
};

}  // namespace wb::gui
