// The coloured banner that states a verdict (histogram: chi2 accepted or
// rejected; compare: the z-test or a report case passed or failed): a
// headline, what was tested and the numbers behind it.
#pragma once

#include <imgui.h>

#include <string>

namespace wb::gui {

enum class Verdict { Pending, Good, Bad };

struct BannerText {
    std::string headline, subject, detail;
};

// Draws at the cursor across `width` and records the rectangle as `region`
// (and whether the verdict is good as `region`.good) for the tests.
void draw_verdict_banner(const char* region, float width, Verdict verdict, const BannerText& text);

}  // namespace wb::gui
