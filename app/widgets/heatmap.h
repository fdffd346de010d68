// Scalar fields drawn through the heatmap shader: histogram panels and the
// colour bars that go with them (the bar is the same shader on a ramp, so it
// can never disagree with the panel).
#pragma once

#include "app/gl/render_target.h"
#include "app/gl/texture.h"
#include "app/views/workbench.h"

#include <imgui.h>

#include <optional>

namespace wb::gui {

enum Colormap : int { Magma = 0, Turbo = 1, Diverging = 2 };

struct HeatmapPanel {
    RenderTarget target;
    Texture values;
};

// Draws `panel.values` (rows from the top) mapped by [lo, hi] at the cursor
// with `size`; returns the cell (x, y) under the mouse, if any.
std::optional<ImVec2> draw_heatmap(const Programs& programs, HeatmapPanel& panel, float lo, float hi, int colormap,
                                   const ImVec2& size);

// A vertical colour bar of `height` with its range written beside it. The
// bar spans field values [lo, hi]; `label_of` turns a field value into the
// number printed (for fields stored on a log scale), identity by default.
void draw_color_bar(const Programs& programs, RenderTarget& target, float lo, float hi, int colormap, float height,
                    const char* label_format = "%.3g", float (*label_of)(float) = nullptr);

}  // namespace wb::gui
