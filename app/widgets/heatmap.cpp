#include "app/widgets/heatmap.h"

#include <algorithm>

namespace wb::gui {

namespace {

const float Background[4] = {0.0f, 0.0f, 0.0f, 1.0f};

void draw_field(const Programs& programs, RenderTarget& target, const Texture* values, float lo, float hi,
                int colormap, const ImVec2& size) {
    target.begin(static_cast<int>(size.x), static_cast<int>(size.y), Background);
    const ShaderProgram& p = *programs.heatmap;
    p.use();
    if (values) values->bind(0);
    p.set("values", 0);
    p.set("value_range", Eigen::Vector2f(lo, hi));
    p.set("colormap", colormap);
    p.set("show_ramp", values ? 0 : 1);
    glDisable(GL_DEPTH_TEST);
    programs.draw_quad();
    target.end();
    // The FBO's first row is the bottom: flip v.
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(target.texture())), size, ImVec2(0, 1), ImVec2(1, 0));
}

}  // namespace

std::optional<ImVec2> draw_heatmap(const Programs& programs, HeatmapPanel& panel, float lo, float hi, int colormap,
                                   const ImVec2& size) {
    draw_field(programs, panel.target, &panel.values, lo, hi, colormap, size);
    if (!ImGui::IsItemHovered() || panel.values.empty()) return std::nullopt;
    const ImVec2 min = ImGui::GetItemRectMin(), mouse = ImGui::GetIO().MousePos;
    const float cx = (mouse.x - min.x) / size.x * static_cast<float>(panel.values.width());
    const float cy = (mouse.y - min.y) / size.y * static_cast<float>(panel.values.height());
    return ImVec2(std::clamp(cx, 0.0f, panel.values.width() - 1.0f), std::clamp(cy, 0.0f, panel.values.height() - 1.0f));
}

void draw_color_bar(const Programs& programs, RenderTarget& target, float lo, float hi, int colormap, float height,
                    const char* label_format, float (*label_of)(float)) {
    auto label = [&](float v) { return label_of ? label_of(v) : v; };
    ImGui::BeginGroup();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    draw_field(programs, target, nullptr, 0.0f, 1.0f, colormap, ImVec2(14, height));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    char text[64];
    const float x = origin.x + 18;
    const int ticks = 4;
    for (int i = 0; i <= ticks; ++i) {
        const float t = static_cast<float>(i) / ticks;
        snprintf(text, sizeof(text), label_format, label(lo + (hi - lo) * (1 - t)));
        const float y = origin.y + t * height;
        dl->AddLine(ImVec2(origin.x + 14, y), ImVec2(origin.x + 17, y), IM_COL32(220, 220, 220, 255));
        dl->AddText(ImVec2(x, std::clamp(y - 7, origin.y - 2, origin.y + height - 14)), IM_COL32(220, 220, 220, 255), text);
    }
    ImGui::EndGroup();
}

}  // namespace wb::gui
