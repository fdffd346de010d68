// A view of the workbench: one tab of the main area plus its controls in the
// side panel. Views only draw and hand work to BackgroundJobs.
#pragma once

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace wb::gui {

class View {
public:
    virtual ~View() = default;
    // Tab label and --view name.
    virtual const char* title() const = 0;
    virtual const char* name() const = 0;
    // Controls shown in the side panel while this view is active.
    virtual void draw_sidebar() {}
    // Called every frame for every view, visible or not: takes finished
    // background results so that hidden views do not stay busy.
    virtual void update() {}
    // The main area; `size` is the space available.
    virtual void draw_content(const ImVec2& size) = 0;
    // True while background work for what is on screen is still running
    // (screenshots wait for it).
    virtual bool busy() const { return false; }
    // Files dropped on the window while this view is active.
    virtual void on_drop(const std::vector<std::string>&) {}
    virtual void load_settings(const nlohmann::json&) {}
    virtual void save_settings(nlohmann::json&) const {}
};

}  // namespace wb::gui
