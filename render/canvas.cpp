// Canvas (draw lists over an area, opaque fills), the theme and the colour helpers of
// render/plot.hpp.
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>

#include "render/plot.hpp"

namespace adl::render {

Color palette::cycle(size_t i) {
  static const Color colors[] = {blue, vermillion, green, purple, orange, sky, black};
  return colors[i % (sizeof(colors) / sizeof(colors[0]))];
}

Color palette::reference_shade(size_t i) {
  static const Color shades[] = {reference, black, {110, 110, 110, 255}};
  return shades[i % (sizeof(shades) / sizeof(shades[0]))];
}

ImU32 to_imgui(Color c) { return IM_COL32(c.r, c.g, c.b, c.a); }

Theme Theme::light() {
  Theme t;
  t.frame_background = IM_COL32(246, 246, 244, 255);
  t.plot_background = IM_COL32(255, 255, 255, 255);
  t.axis = IM_COL32(40, 40, 40, 255);
  t.grid = IM_COL32(228, 228, 228, 255);
  t.text = IM_COL32(20, 20, 20, 255);
  t.muted_text = IM_COL32(90, 90, 90, 255);
  t.shade = IM_COL32(205, 205, 205, 255);
  t.mark = IM_COL32(252, 222, 160, 255);  // warm tint: a meaning apart from the grey
  t.legend_background = IM_COL32(255, 255, 255, 240);
  return t;
}

Canvas::Canvas(std::string id, const Rect& area, std::vector<SolidFill>* fills)
    : id_(std::move(id)), area_(area), fills_(fills) {
  begin();
}

void Canvas::fill(const Rect& r, ImU32 color) {
  const Rect whole{std::round(r.x0), std::round(r.y0), std::round(r.x1), std::round(r.y1)};
  if (whole.width() <= 0 || whole.height() <= 0) return;
  if (fills_)
    fills_->push_back({whole, color});
  else
    get(4)->AddRectFilled(ImVec2(whole.x0, whole.y0), ImVec2(whole.x1, whole.y1), color);
}

Canvas::~Canvas() { ImGui::End(); }

void Canvas::begin() {
  constexpr ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoInputs |
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
      ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  ImGui::SetNextWindowPos(ImVec2(area_.x0, area_.y0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(std::max(1.0f, area_.width()), std::max(1.0f, area_.height())),
                           ImGuiCond_Always);
  const std::string name = "##" + id_ + "." + std::to_string(lists_++);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGui::Begin(name.c_str(), nullptr, flags);
  // Stack windows in the order they are drawn this frame, whatever earlier frames did.
  ImGui::BringWindowToDisplayFront(ImGui::GetCurrentWindow());
  ImGui::PopStyleVar(2);
  list_ = ImGui::GetWindowDrawList();
  for (const Rect& r : clips_) list_->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
}

ImDrawList* Canvas::get(int vertices) {
  if (list_->VtxBuffer.Size + vertices > 65535) {
    ImGui::End();
    begin();
  }
  return list_;
}

void Canvas::push_clip(const Rect& r) {
  clips_.push_back(r);
  list_->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
}

void Canvas::pop_clip() {
  clips_.pop_back();
  list_->PopClipRect();
}

}  // namespace adl::render
