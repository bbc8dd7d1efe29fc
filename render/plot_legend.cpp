// The legend and the notes of a panel.
#include <algorithm>
#include <cmath>

#include "render/plot_parts.hpp"

namespace adl::render::plot_parts {

namespace {

// A box of text lines (notes) or legend entries anchored at a corner of the plot.
ImVec2 corner_origin(const Rect& plot, Corner corner, ImVec2 box, float inset) {
  const bool right = corner == Corner::TopRight || corner == Corner::BottomRight;
  const bool bottom = corner == Corner::BottomRight || corner == Corner::BottomLeft;
  return ImVec2(right ? plot.x1 - inset - box.x : plot.x0 + inset,
                bottom ? plot.y1 - inset - box.y : plot.y0 + inset);
}

bool overlap(const Rect& a, const Rect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

}  // namespace

Rect draw_legend(Canvas& canvas, const Panel& panel, const Rect& plot, const Fonts& f,
                 const Theme& theme) {
  std::vector<const Series*> entries;
  for (const auto& s : panel.series)
    if (!s.label.empty()) entries.push_back(&s);
  const bool shade_entry = !panel.shaded_label.empty() && !panel.shaded.empty();
  if (entries.empty() && !shade_entry) return {};
  const TextStyle style = label_style(f);
  const float sample = 28.0f * f.scale, gap = 6.0f * f.scale, line_h = f.label->FontSize * 1.25f;
  float text_w = 0;
  for (const Series* s : entries) text_w = std::max(text_w, measure_text(style, s->label).x);
  if (shade_entry) text_w = std::max(text_w, measure_text(style, panel.shaded_label).x);
  const size_t count = entries.size() + (shade_entry ? 1 : 0);
  const ImVec2 box(gap * 3 + sample + text_w, gap * 2 + line_h * count);
  const ImVec2 o = corner_origin(plot, panel.legend, box, 8.0f * f.scale);
  ImDrawList* list = canvas.get(int(64 + 4 * 64 * count));
  list->AddRectFilled(o, ImVec2(o.x + box.x, o.y + box.y), theme.legend_background, 3.0f * f.scale);
  list->AddRect(o, ImVec2(o.x + box.x, o.y + box.y), theme.grid, 3.0f * f.scale, 0, f.scale);
  float y = o.y + gap;
  for (const Series* s : entries) {
    // Half-pixel centre: odd line widths cover whole pixel rows.
    draw_legend_sample(canvas, *s, ImVec2(o.x + gap, std::floor(y + line_h / 2) + 0.5f), sample, f);
    list = canvas.get(int(4 * s->label.size() + 16));
    draw_text_aligned(list, style, ImVec2(o.x + 2 * gap + sample, y + line_h / 2), 0, 0.5f,
                      theme.text, s->label);
    y += line_h;
  }
  if (shade_entry) {
    list = canvas.get(int(4 * panel.shaded_label.size() + 16));
    list->AddRectFilled(ImVec2(o.x + gap, y + line_h * 0.2f),
                        ImVec2(o.x + gap + sample, y + line_h * 0.8f), theme.shade);
    draw_text_aligned(list, style, ImVec2(o.x + 2 * gap + sample, y + line_h / 2), 0, 0.5f,
                      theme.text, panel.shaded_label);
  }
  return {o.x, o.y, o.x + box.x, o.y + box.y};
}

void draw_notes(ImDrawList* list, const Panel& panel, const Rect& plot, const Rect& legend,
                const Fonts& f, const Theme& theme) {
  if (panel.notes.empty()) return;
  const TextStyle style = label_style(f);
  const float gap = 5.0f * f.scale, line_h = f.label->FontSize * 1.2f;
  float w = 0;
  for (const auto& n : panel.notes) w = std::max(w, measure_text(style, n).x);
  const ImVec2 box(w + 2 * gap, line_h * panel.notes.size() + 2 * gap);
  ImVec2 o = corner_origin(plot, panel.notes_corner, box, 8.0f * f.scale);
  const Rect mine{o.x, o.y, o.x + box.x, o.y + box.y};
  if (legend.width() > 0 && overlap(mine, legend)) {
    const bool legend_bottom = panel.legend == Corner::BottomLeft || panel.legend == Corner::BottomRight;
    const bool legend_right = panel.legend == Corner::TopRight || panel.legend == Corner::BottomRight;
    o.x = legend_right ? legend.x1 - box.x : legend.x0;
    o.y = legend_bottom ? legend.y0 - 4 * f.scale - box.y : legend.y1 + 4 * f.scale;
  }
  list->AddRectFilled(o, ImVec2(o.x + box.x, o.y + box.y), theme.legend_background, 3.0f * f.scale);
  float y = o.y + gap;
  for (const auto& n : panel.notes) {
    draw_text(list, style, ImVec2(o.x + gap, y), theme.text, n);
    y += line_h;
  }
}

}  // namespace adl::render::plot_parts
