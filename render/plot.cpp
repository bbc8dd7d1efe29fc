// Panels: their layout (axes box, ranges) and drawing (shading, grid, series, ticks,
// titles, legend, notes). The parts are in plot_parts.hpp.
#include "render/plot.hpp"

#include <algorithm>
#include <cmath>

#include "render/plot_parts.hpp"

namespace adl::render {

namespace plot_parts {

void draw_bands(Canvas& canvas, const std::vector<Interval>& bands, const AxisMap& x,
                const Rect& plot, ImU32 color) {
  for (const auto& b : bands) {
    if (!x.valid(b.from) || !x.valid(b.to)) continue;
    float a = x.to_pixel(b.from), c = x.to_pixel(b.to);
    if (a > c) std::swap(a, c);
    a = std::max(a, plot.x0);
    c = std::min(c, plot.x1);
    if (c > a) canvas.fill({a, plot.y0, c, plot.y1}, color);
  }
}

}  // namespace plot_parts

using namespace plot_parts;

namespace {

std::vector<const std::vector<double>*> xs_of(const Panel& p) {
  std::vector<const std::vector<double>*> v;
  for (const auto& s : p.series) v.push_back(&s.x);
  return v;
}
std::vector<const std::vector<double>*> ys_of(const Panel& p) {
  std::vector<const std::vector<double>*> v;
  for (const auto& s : p.series) v.push_back(&s.y);
  return v;
}

}  // namespace

PanelGeometry layout_panel(const Panel& panel, const Rect& outer, const Fonts& f) {
  PanelGeometry g;
  g.outer = outer;
  axis_range(panel.x, xs_of(panel), g.x.lo, g.x.hi);
  axis_range(panel.y, ys_of(panel), g.y.lo, g.y.hi);
  g.x.log = panel.x.log;
  g.y.log = panel.y.log;
  const TextStyle labels = label_style(f);
  float label_w = 0;
  const Rect guess{outer.x0, outer.y0 + 3 * f.title->FontSize, outer.x1, outer.y1 - 3 * f.title->FontSize};
  for (const auto& t : nice_ticks(g.y.lo, g.y.hi, g.y.log,
                                  g.y.log ? log_tick_target(guess, f) : y_tick_target(guess, f)))
    if (t.major) label_w = std::max(label_w, measure_text(labels, t.label).x);
  const float p = pad(f);
  const float title_h = f.title->FontSize;
  const float left = p + (panel.y.title.empty() ? 0 : title_h + p) + label_w + tick_length(f) + p;
  const float bottom = p + (panel.x.title.empty() ? 0 : title_h + p) + f.label->FontSize + tick_length(f) + p;
  const float top = panel.title.empty() ? 2 * p : title_h + 2 * p;
  // The last x tick label sticks out by half its width.
  const float right = 3 * p + 0.5f * measure_text(labels, "0.000").x;
  g.plot = {std::floor(outer.x0 + left), std::floor(outer.y0 + top), std::floor(outer.x1 - right),
            std::floor(outer.y1 - bottom)};
  g.x.p0 = g.plot.x0;
  g.x.p1 = g.plot.x1;
  g.y.p0 = g.plot.y1;  // y grows upwards
  g.y.p1 = g.plot.y0;
  place_legend_and_notes(panel, g, f);
  return g;
}

void place_legend_and_notes(const Panel& panel, PanelGeometry& g, const Fonts& f) {
  g.legend = legend_box(panel, g, f);
  g.notes = notes_box(panel, g, g.legend, f);
}

void draw_panel(Canvas& canvas, const Panel& panel, const PanelGeometry& g, const Fonts& f,
                const Theme& theme) {
  const Rect& r = g.plot;
  const ImVec2 a(r.x0, r.y0), b(r.x1, r.y1);
  ImDrawList* list = canvas.get(4096);
  canvas.fill(r, theme.plot_background);
  const auto xt = nice_ticks(g.x.lo, g.x.hi, g.x.log, x_tick_target(r, f));
  const auto yt = nice_ticks(g.y.lo, g.y.hi, g.y.log,
                             g.y.log ? log_tick_target(r, f) : y_tick_target(r, f));
  canvas.push_clip(r);
  draw_bands(canvas, panel.shaded, g.x, r, theme.shade);
  draw_bands(canvas, panel.marked, g.x, r, theme.mark);
  for (const auto& t : xt)
    if (t.major) {
      const float x = std::floor(g.x.to_pixel(t.value)) + 0.5f;
      list->AddLine(ImVec2(x, r.y0), ImVec2(x, r.y1), theme.grid, 1.0f);
    }
  for (const auto& t : yt)
    if (t.major) {
      const float y = std::floor(g.y.to_pixel(t.value)) + 0.5f;
      list->AddLine(ImVec2(r.x0, y), ImVec2(r.x1, y), theme.grid, 1.0f);
    }
  for (const auto& s : panel.series) draw_series(canvas, s, g, f);
  canvas.pop_clip();
  list = canvas.get(8192);
  list->AddRect(ImVec2(r.x0 - 0.5f, r.y0 - 0.5f), ImVec2(r.x1 + 0.5f, r.y1 + 0.5f), theme.axis, 0,
                0, 1.0f * std::max(1.0f, f.scale));
  const TextStyle labels = label_style(f), titles = title_style(f);
  const float tl = tick_length(f), p = pad(f);
  for (const auto& t : xt) {
    const float x = std::floor(g.x.to_pixel(t.value)) + 0.5f;
    const float len = t.major ? tl : tl * 0.55f;
    list->AddLine(ImVec2(x, r.y1), ImVec2(x, r.y1 + len), theme.axis, 1.0f);
    if (t.major)
      draw_text_aligned(list, labels, ImVec2(x, r.y1 + tl + p * 0.5f), 0.5f, 0, theme.text, t.label);
  }
  for (const auto& t : yt) {
    const float y = std::floor(g.y.to_pixel(t.value)) + 0.5f;
    const float len = t.major ? tl : tl * 0.55f;
    list->AddLine(ImVec2(r.x0 - len, y), ImVec2(r.x0, y), theme.axis, 1.0f);
    if (t.major)
      draw_text_aligned(list, labels, ImVec2(r.x0 - tl - p * 0.5f, y), 1.0f, 0.5f, theme.text, t.label);
  }
  if (!panel.x.title.empty())
    draw_text_aligned(list, titles, ImVec2(0.5f * (r.x0 + r.x1), g.outer.y1 - p), 0.5f, 1.0f,
                      theme.text, panel.x.title);
  if (!panel.y.title.empty())
    draw_text_vertical(list, titles,
                       ImVec2(std::floor(g.outer.x0 + p + f.title->FontSize / 2),
                              std::floor(0.5f * (r.y0 + r.y1))),
                       theme.text, panel.y.title);
  if (!panel.title.empty())
    draw_text_aligned(list, titles, ImVec2(0.5f * (r.x0 + r.x1), r.y0 - p), 0.5f, 1.0f, theme.text,
                      panel.title);
  draw_legend(canvas, panel, g, f, theme);
  draw_notes(canvas.get(4096), panel, g, f, theme);
}

}  // namespace adl::render
