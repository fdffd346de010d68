// The five views, in tab order.
#pragma once

#include "app/views/view.h"
#include "app/views/workbench.h"

#include <memory>
#include <vector>

namespace wb::gui {

std::unique_ptr<View> make_explorer_view(Workbench& workbench);
std::unique_ptr<View> make_histogram_view(Workbench& workbench);
std::unique_ptr<View> make_sweep_view(Workbench& workbench);
std::unique_ptr<View> make_compare_view(Workbench& workbench);
std::unique_ptr<View> make_render_view(Workbench& workbench);

inline std::vector<std::unique_ptr<View>> make_views(Workbench& workbench) {
    std::vector<std::unique_ptr<View>> views;
    views.push_back(make_explorer_view(workbench));
    views.push_back(make_histogram_view(workbench));
    views.push_back(make_sweep_view(workbench));
    views.push_back(make_compare_view(workbench));
    views.push_back(make_render_view(workbench));
    return views;
}

}  // namespace wb::gui
