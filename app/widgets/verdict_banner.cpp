#include "app/widgets/verdict_banner.h"

#include "app/core/screenshot.h"

#include <cmath>
#include <string>

namespace wb::gui {

namespace {

const ImVec4 GoodColor(0.13f, 0.55f, 0.25f, 1.0f);
const ImVec4 BadColor(0.72f, 0.14f, 0.14f, 1.0f);
const ImVec4 PendingColor(0.30f, 0.30f, 0.34f, 1.0f);

}  // namespace

void draw_verdict_banner(const char* region, float width, Verdict verdict, const BannerText& text) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float height = 78;
    const ImVec4 color = verdict == Verdict::Good ? GoodColor : verdict == Verdict::Bad ? BadColor : PendingColor;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), ImGui::ColorConvertFloat4ToU32(color), 4);
    dl->PushClipRect(origin, ImVec2(origin.x + width - 8, origin.y + height), true);
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize() * 1.25f, ImVec2(origin.x + 12, origin.y + 7), IM_COL32_WHITE,
                text.headline.c_str());
    dl->AddText(ImVec2(origin.x + 12, origin.y + 33), IM_COL32(235, 235, 235, 255), text.subject.c_str());
    dl->AddText(ImVec2(origin.x + 12, origin.y + 53), IM_COL32(255, 255, 255, 255), text.detail.c_str());
    dl->PopClipRect();
    if (verdict == Verdict::Pending) {
        // A dot swinging to and fro: work in progress.
        const float t = static_cast<float>(ImGui::GetTime());
        const float x = origin.x + width - 150 + 60 * (0.5f + 0.5f * std::sin(t * 4));
        dl->AddCircleFilled(ImVec2(x + 20, origin.y + height / 2), 6, IM_COL32_WHITE);
    }
    Regions::instance().add(region, origin.x, origin.y, width, height);
    if (verdict != Verdict::Pending) Regions::instance().add_value(std::string(region) + ".good", verdict == Verdict::Good);
    ImGui::Dummy(ImVec2(width, height + 6));
}

}  // namespace wb::gui
