// State shared by the views: the current selection, the GL programs and a
// way to switch tabs.
#pragma once

#include "app/core/options.h"
#include "app/core/plugin_watcher.h"
#include "app/core/selection.h"
#include "app/gl/shader.h"

#include <functional>
#include <memory>
#include <string>

namespace wb::gui {

struct Programs {
    std::unique_ptr<ShaderProgram> colored;  // lines with a colour per vertex
    std::unique_ptr<ShaderProgram> points;   // samples coloured through a colormap
    std::unique_ptr<ShaderProgram> heatmap;  // scalar fields and colour bars
    std::unique_ptr<ShaderProgram> image;    // image comparison
    GLuint empty_vao = 0;                    // for the buffer-less quad
    void create();
    void destroy();
    // Draws the full-viewport quad of quad.vert.glsl with the bound program.
    void draw_quad() const;
};

struct Workbench {
    GuiOptions options;
    // The --plugin libraries, reloaded when rebuilt; its status line is shown
    // under the title.
    std::unique_ptr<PluginWatcher> plugins;
    Selection selection;
    Programs programs;
    std::function<void(const std::string&)> show_view;
    // Set while --measure-fps times the frames: the explorer's camera orbits
    // so that every frame redraws the whole point cloud.
    bool orbit = false;
    std::size_t explorer_points = 0;  // points the explorer draws, for the report
    bool screenshot_mode() const { return !options.screenshot.empty(); }
    bool unattended() const { return screenshot_mode() || options.measure_fps > 0; }
};

}  // namespace wb::gui
