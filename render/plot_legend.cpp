// The legend and the notes of a panel, each placed where it covers the least data: the
// preferred corner first, then the other corners and the middles of the top and bottom
// edges; the notes also keep clear of the legend.
#include <algorithm>
#include <cmath>

#include "render/plot_parts.hpp"

namespace adl::render::plot_parts {

namespace {

bool overlap(const Rect& a, const Rect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// The places a box of this size may go, the preferred corner first.
std::vector<Rect> candidate_boxes(const Rect& plot, Corner preferred, ImVec2 box, float inset) {
  const float left = plot.x0 + inset, right = plot.x1 - inset - box.x;
  const float top = plot.y0 + inset, bottom = plot.y1 - inset - box.y;
  const float middle = std::floor(0.5f * (plot.x0 + plot.x1 - box.x));
  auto at = [&](float x, float y) { return Rect{x, y, x + box.x, y + box.y}; };
  auto corner = [&](Corner c) {
    const bool r = c == Corner::TopRight || c == Corner::BottomRight;
    const bool b = c == Corner::BottomRight || c == Corner::BottomLeft;
    return at(r ? right : left, b ? bottom : top);
  };
  std::vector<Rect> boxes = {corner(preferred)};
  for (Corner c : {Corner::TopRight, Corner::TopLeft, Corner::BottomRight, Corner::BottomLeft})
    if (c != preferred) boxes.push_back(corner(c));
  boxes.push_back(at(middle, top));
  boxes.push_back(at(middle, bottom));
  return boxes;
}

// Data under a box: points inside it, and samples every 2 px along the lines.
size_t covered(const Panel& panel, const PanelGeometry& g, const Rect& box) {
  size_t n = 0;
  for (const auto& s : panel.series) {
    bool have_last = false;
    ImVec2 last;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!g.x.valid(s.x[i]) || !g.y.valid(s.y[i])) {
        have_last = false;
        continue;
      }
      const ImVec2 p(g.x.to_pixel(s.x[i]), g.y.to_pixel(s.y[i]));
      if (s.style != SeriesStyle::Points && have_last) {
        const float len = std::hypot(p.x - last.x, p.y - last.y);
        const int steps = std::min(2000, int(len / 2.0f));
        for (int k = 1; k < steps; ++k) {
          const float t = float(k) / float(steps);
          n += box.contains(last.x + t * (p.x - last.x), last.y + t * (p.y - last.y));
        }
      }
      n += box.contains(p.x, p.y) ? (s.style == SeriesStyle::Points ? 4 : 1) : 0;
      last = p, have_last = true;
    }
  }
  return n;
}

// The least covered of the candidates that stay clear of `avoid` (when any does).
Rect place(const Panel& panel, const PanelGeometry& g, Corner preferred, ImVec2 box, float inset,
           const Rect& avoid) {
  Rect best{};
  size_t best_n = size_t(-1);
  for (const Rect& r : candidate_boxes(g.plot, preferred, box, inset)) {
    if (avoid.width() > 0 && overlap(r, avoid)) continue;
    const size_t n = covered(panel, g, r);
    if (n < best_n) best = r, best_n = n;
    if (n == 0) break;
  }
  if (best_n != size_t(-1)) return best;
  // No place clear of `avoid`: beside, below or above it, the first that fits the plot, else
  // the candidate overlapping it least.
  const float gap = 0.5f * inset;
  const Rect around[] = {
      {avoid.x0 - gap - box.x, avoid.y0, avoid.x0 - gap, avoid.y0 + box.y},
      {avoid.x1 - box.x, avoid.y1 + gap, avoid.x1, avoid.y1 + gap + box.y},
      {avoid.x1 - box.x, avoid.y0 - gap - box.y, avoid.x1, avoid.y0 - gap}};
  for (const Rect& r : around)
    if (r.x0 >= g.plot.x0 && r.x1 <= g.plot.x1 && r.y0 >= g.plot.y0 && r.y1 <= g.plot.y1) return r;
  float least = INFINITY;
  for (const Rect& r : candidate_boxes(g.plot, preferred, box, inset)) {
    const float w = std::min(r.x1, avoid.x1) - std::max(r.x0, avoid.x0);
    const float h = std::min(r.y1, avoid.y1) - std::max(r.y0, avoid.y0);
    const float area = std::max(0.0f, w) * std::max(0.0f, h);
    if (area < least) least = area, best = r;
  }
  return best;
}

}  // namespace

Rect legend_box(const Panel& panel, const PanelGeometry& g, const Fonts& f) {
  size_t count = 0;
  float text_w = 0;
  const TextStyle style = label_style(f);
  for (const auto& s : panel.series)
    if (!s.label.empty()) ++count, text_w = std::max(text_w, measure_text(style, s.label).x);
  for (const auto* label : {&panel.shaded_label, &panel.marked_label})
    if (!label->empty()) ++count, text_w = std::max(text_w, measure_text(style, *label).x);
  if (count == 0) return {};
  const float sample = 28.0f * f.scale, gap = 6.0f * f.scale, line_h = f.label->FontSize * 1.25f;
  const ImVec2 box(std::ceil(gap * 3 + sample + text_w), std::ceil(gap * 2 + line_h * count));
  return place(panel, g, panel.legend, box, 8.0f * f.scale, {});
}

void draw_legend(Canvas& canvas, const Panel& panel, const PanelGeometry& g, const Fonts& f,
                 const Theme& theme) {
  const Rect& r = g.legend;
  if (r.width() <= 0) return;
  const TextStyle style = label_style(f);
  const float sample = 28.0f * f.scale, gap = 6.0f * f.scale, line_h = f.label->FontSize * 1.25f;
  const ImVec2 o(r.x0, r.y0);
  ImDrawList* list = canvas.get(int(64 + 4 * 64 * (panel.series.size() + 2)));
  list->AddRectFilled(o, ImVec2(r.x1, r.y1), theme.legend_background, 3.0f * f.scale);
  list->AddRect(o, ImVec2(r.x1, r.y1), theme.grid, 3.0f * f.scale, 0, f.scale);
  float y = o.y + gap;
  for (const auto& s : panel.series) {
    if (s.label.empty()) continue;
    // Half-pixel centre: odd line widths cover whole pixel rows.
    draw_legend_sample(canvas, s, ImVec2(o.x + gap, std::floor(y + line_h / 2) + 0.5f), sample, f);
    list = canvas.get(int(4 * s.label.size() + 16));
    draw_text_aligned(list, style, ImVec2(o.x + 2 * gap + sample, y + line_h / 2), 0, 0.5f,
                      theme.text, s.label);
    y += line_h;
  }
  const std::pair<const std::string*, ImU32> bands[] = {{&panel.shaded_label, theme.shade},
                                                         {&panel.marked_label, theme.mark}};
  for (const auto& [label, color] : bands) {
    if (label->empty()) continue;
    list = canvas.get(int(4 * label->size() + 16));
    list->AddRectFilled(ImVec2(o.x + gap, y + line_h * 0.2f),
                        ImVec2(o.x + gap + sample, y + line_h * 0.8f), color);
    draw_text_aligned(list, style, ImVec2(o.x + 2 * gap + sample, y + line_h / 2), 0, 0.5f,
                      theme.text, *label);
    y += line_h;
  }
}

Rect notes_box(const Panel& panel, const PanelGeometry& g, const Rect& legend, const Fonts& f) {
  if (panel.notes.empty()) return {};
  const TextStyle style = label_style(f);
  const float gap = 5.0f * f.scale, line_h = f.label->FontSize * 1.2f;
  float w = 0;
  for (const auto& n : panel.notes) w = std::max(w, measure_text(style, n).x);
  const ImVec2 box(std::ceil(w + 2 * gap), std::ceil(line_h * panel.notes.size() + 2 * gap));
  return place(panel, g, panel.notes_corner, box, 8.0f * f.scale, legend);
}

void draw_notes(ImDrawList* list, const Panel& panel, const PanelGeometry& g, const Fonts& f,
                const Theme& theme) {
  const Rect& r = g.notes;
  if (r.width() <= 0) return;
  const TextStyle style = label_style(f);
  const float gap = 5.0f * f.scale, line_h = f.label->FontSize * 1.2f;
  list->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), theme.legend_background, 3.0f * f.scale);
  float y = r.y0 + gap;
  for (const auto& n : panel.notes) {
    draw_text(list, style, ImVec2(r.x0 + gap, y), theme.text, n);
    y += line_h;
  }
}

}  // namespace adl::render::plot_parts
