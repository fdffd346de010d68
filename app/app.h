// The workbench application: window, ImGui, the views and the main loop.
#pragma once

#include "app/core/options.h"
#include "app/core/settings.h"
#include "app/views/view.h"
#include "app/views/workbench.h"

#include <memory>
#include <stdexcept>
#include <vector>

struct GLFWwindow;

namespace wb::gui {

class Application {
public:
    // Creates the window and GL context; throws NoDisplayError when no
    // display can be opened.
    explicit Application(const GuiOptions& options);
    ~Application();

    // Runs until the window is closed (or the screenshot is written).
    // Returns the process exit code.
    int run();

    // Makes the view called `name` the active tab (used by the sweep view to
    // open a cell in the explorer or histogram).
    void show_view(const std::string& name);

private:
    void create_views();
    void on_drop(int count, const char** paths);
    void draw_frame();
    bool any_view_busy() const;
    void save_settings();

    Workbench workbench_;
    Settings settings_;
    GLFWwindow* window_ = nullptr;
    std::vector<std::unique_ptr<View>> views_;
    int active_view_ = 0;
    int requested_view_ = -1;
};

struct NoDisplayError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace wb::gui
