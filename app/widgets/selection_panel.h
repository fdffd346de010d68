// Side-panel widgets that edit the shared Selection: warp or BSDF picker,
// the parameters that apply to it, incident direction, sample count, seed.
#pragma once

#include "app/core/selection.h"

namespace wb::gui {

struct SelectionPanelOptions {
    bool show_samples = true;     // sample count slider
    bool show_point_set = false;  // independent / grid / stratified (explorer only)
    bool show_resolution = false; // histogram resolution
};

// Returns true when the selection changed (and touches it).
bool draw_selection_panel(Selection& selection, const SelectionPanelOptions& options);

// ImGui::SliderFloat with a logarithmic scale (alpha 1e-4 ... 1).
bool log_slider(const char* label, float* value, float lo, float hi, const char* format = "%.4g");

}  // namespace wb::gui
