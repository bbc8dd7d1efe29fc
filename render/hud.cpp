#include "render/hud.hpp"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace adl::render {
namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
    ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs |
    ImGuiWindowFlags_NoScrollbar;

// Opens a titled panel window at rect; returns its content rectangle.
Rect begin_panel(const char* id, const std::string& title, const Rect& rect,
                 std::vector<SolidFill>& fills) {
  fills.push_back({rect, IM_COL32(255, 255, 255, 255)});
  ImGui::SetNextWindowPos(ImVec2(rect.x0, rect.y0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.width(), rect.height()), ImGuiCond_Always);
  const std::string name = title + "###" + id;
  ImGui::Begin(name.c_str(), nullptr, kPanelFlags);
  ImGui::BringWindowToDisplayFront(ImGui::GetCurrentWindow());  // stacked in drawing order
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  const ImVec2 hi(ImGui::GetWindowPos().x + ImGui::GetWindowWidth() - ImGui::GetStyle().WindowPadding.x,
                  ImGui::GetWindowPos().y + ImGui::GetWindowHeight() - ImGui::GetStyle().WindowPadding.y);
  return {lo.x, lo.y, hi.x, hi.y};
}

}  // namespace

void apply_hud_style(ImGuiStyle& style, float scale) {
  ImGui::StyleColorsLight(&style);
  style.WindowRounding = 0;
  style.WindowBorderSize = 1;
  style.WindowPadding = ImVec2(8, 6);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(1, 1, 1, 0);  // filled opaque before the ImGui pass
  style.Colors[ImGuiCol_TitleBg] = ImVec4(0.86f, 0.88f, 0.92f, 1);
  style.Colors[ImGuiCol_TitleBgActive] = style.Colors[ImGuiCol_TitleBg];
  style.Colors[ImGuiCol_Border] = ImVec4(0.7f, 0.7f, 0.7f, 1);
  style.ScaleAllSizes(scale);
}

void draw_hud_panel(const char* id, const std::string& title, const std::vector<HudLine>& lines,
                    const Rect& rect, const Fonts& f, const Theme& theme,
                    std::vector<SolidFill>& fills) {
  const Rect content = begin_panel(id, title, rect, fills);
  ImDrawList* list = ImGui::GetWindowDrawList();
  const TextStyle style{f.hud, f.small, true}, smaller{f.small, f.small, true};
  float key_w = 0;
  for (const auto& l : lines)
    if (!l.wide) key_w = std::max(key_w, measure_text(style, l.key).x);
  key_w = std::min(key_w, 0.5f * content.width());
  const float line_h = std::floor(f.hud->FontSize * 1.3f);
  const float value_x = std::floor(content.x0 + key_w + 10 * f.scale);
  // Text that does not fit its room is drawn smaller, then cut with an ellipsis: never
  // past the panel's edge. Returns the width drawn.
  auto fitted = [&](const std::string& text, float room, ImVec2 at, ImU32 color, bool right) {
    for (const TextStyle* s : {&style, &smaller}) {
      const float w = measure_text(*s, text).x;
      if (w <= room) {
        draw_text(list, *s, ImVec2(std::floor(right ? at.x + room - w : at.x), at.y), color, text);
        return;
      }
    }
    std::string cut = text;
    while (!cut.empty() && measure_text(smaller, cut + "…").x > room) {
      cut.pop_back();
      while (!cut.empty() && (uint8_t(cut.back()) & 0xC0) == 0x80) cut.pop_back();
      if (!cut.empty() && (uint8_t(cut.back()) & 0xC0) == 0xC0) cut.pop_back();
    }
    draw_text(list, smaller, at, color, cut + "…");
  };
  float y = content.y0;
  for (const auto& l : lines) {
    if (y + line_h * (l.wide ? 2 : 1) > content.y1) break;
    if (l.wide) {
      fitted(l.key, content.width(), ImVec2(content.x0, y), theme.muted_text, false);
      y += line_h;
      fitted(l.value, content.width(), ImVec2(content.x0, y), theme.text, true);
    } else {
      fitted(l.key, key_w, ImVec2(content.x0, y), theme.muted_text, false);
      fitted(l.value, content.x1 - value_x, ImVec2(value_x, y), theme.text, false);
    }
    y += line_h;
  }
  ImGui::End();
}

void draw_log_panel(const char* id, const std::vector<std::string>& lines, const Rect& rect,
                    const Fonts& f, const Theme& theme, std::vector<SolidFill>& fills) {
  const Rect content = begin_panel(id, "log", rect, fills);
  ImDrawList* list = ImGui::GetWindowDrawList();
  const TextStyle style{f.hud, f.small, false};
  const float line_h = std::floor(f.hud->FontSize * 1.25f);
  // Long lines wrap at spaces (or anywhere in a long word), continuations indented.
  const float indent = 12 * f.scale;
  std::vector<std::pair<std::string, bool>> rows;  // text, is a continuation
  for (const auto& line : lines) {
    std::string rest = line;
    bool continuation = false;
    while (!rest.empty()) {
      const float room = content.width() - (continuation ? indent : 0);
      size_t cut = rest.size();
      while (cut > 1 && measure_text(style, rest.substr(0, cut)).x > room) {
        const size_t space = rest.rfind(' ', cut - 1);
        cut = (space != std::string::npos && space > 0) ? space : cut - 1;
      }
      // Do not split a UTF-8 sequence.
      while (cut < rest.size() && cut > 1 && (uint8_t(rest[cut]) & 0xC0) == 0x80) --cut;
      rows.push_back({rest.substr(0, cut), continuation});
      rest.erase(0, cut);
      rest.erase(0, rest.find_first_not_of(' ') == std::string::npos ? rest.size()
                                                                    : rest.find_first_not_of(' '));
      continuation = true;
    }
  }
  // The newest rows that fit, oldest of them on top.
  const size_t fit = size_t(std::max(0.0f, std::floor(content.height() / line_h)));
  const size_t first = rows.size() > fit ? rows.size() - fit : 0;
  float y = content.y0;
  for (size_t i = first; i < rows.size(); ++i) {
    draw_text(list, style, ImVec2(content.x0 + (rows[i].second ? indent : 0), y), theme.text,
              rows[i].first);
    y += line_h;
  }
  ImGui::End();
}

}  // namespace adl::render
