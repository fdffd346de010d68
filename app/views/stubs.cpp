#include "app/views/views.h"
namespace wb::gui {
inline namespace stubs {
struct Stub : View {
    const char* t; const char* n;
    Stub(const char* t_, const char* n_) : t(t_), n(n_) {}
    const char* title() const override { return t; }
    const char* name() const override { return n; }
    void draw_content(const ImVec2&) override {
        ImGui::TextWrapped("%s: this view needs the validation engine's checks (validation/checks), which are not in this build yet.", t);
    }
};
}
std::unique_ptr<View> make_sweep_view(Workbench&) { return std::make_unique<Stub>("Sweep", "sweep"); }
}
namespace wb::gui {
std::unique_ptr<View> make_histogram_view(Workbench&) { return std::make_unique<Stub>("Histogram & χ²", "histogram"); }
}
