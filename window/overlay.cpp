#include "window/overlay.hpp"

#include <imgui.h>

#include <cmath>

namespace adl::window {

// Drawn straight into the foreground draw list: one pass, no window to fit (an auto-fitted
// ImGui window would be hidden in its first frame, and a frame here is drawn once).
void draw_banners(const std::vector<Banner>& banners, float width) {
  ImDrawList* list = ImGui::GetForegroundDrawList();
  ImFont* font = ImGui::GetFont();
  const float size = ImGui::GetFontSize(), pad = std::round(0.6f * size);
  float y = 0;
  for (const Banner& b : banners) {
    // Okabe & Ito vermillion for a stop, blue for the replay; white text on both.
    const ImU32 bg = b.kind == Banner::Kind::Stop ? IM_COL32(178, 56, 0, 245) : IM_COL32(0, 90, 153, 235);
    const float wrap = width - 2 * pad;
    const ImVec2 text = font->CalcTextSizeA(size, FLT_MAX, wrap, b.text.c_str());
    const float h = std::ceil(text.y + 2 * pad);
    list->AddRectFilled(ImVec2(0, y), ImVec2(width, y + h), bg);
    list->AddText(font, size, ImVec2(pad, y + pad), IM_COL32(255, 255, 255, 255), b.text.c_str(),
                  nullptr, wrap);
    y += h;
  }
}

}  // namespace adl::window
