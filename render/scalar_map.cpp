// The scalar map picture (scalar_map.hpp): layout, the ImGui pass (axes, ticks, labels, the
// bar's scale, legend, profile panel), then the map's, the bar's, the points' and the
// arrows' pixels written into the frame.
#include "render/scalar_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "render/colormap.hpp"
#include "render/plot_parts.hpp"

namespace adl::render {
namespace {

using plot_parts::label_style;
using plot_parts::pad;
using plot_parts::tick_length;
using plot_parts::title_style;

const std::uint8_t kNoValue[3] = {214, 214, 210};  // pixels without a value (no particles)

bool has_profile(const ScalarMap& m) { return !m.profile.series.empty(); }

// The profile panel as drawn: its vertical axis is the map's z (range, and no title of its own).
Panel side_panel(const ScalarMap& m) {
  Panel panel = m.profile;
  panel.y.min = m.z0, panel.y.max = m.z1;
  panel.y.title.clear();
  return panel;
}

// Ticks along an axis map, as the panels place them.
void draw_ticks(ImDrawList* list, const std::vector<Tick>& ticks, const AxisMap& a, bool vertical,
                float at, float dir, const Fonts& f, const Theme& theme) {
  const TextStyle labels = label_style(f);
  const float tl = tick_length(f), p = pad(f);
  for (const auto& t : ticks) {
    const float q = std::floor(a.to_pixel(t.value)) + 0.5f;
    const float len = (t.major ? tl : tl * 0.55f) * dir;
    if (vertical) {
      list->AddLine(ImVec2(at, q), ImVec2(at + len, q), theme.axis, 1.0f);
      if (t.major)
        draw_text_aligned(list, labels, ImVec2(at + dir * (tl + p * 0.5f), q), dir < 0 ? 1.0f : 0.0f,
                          0.5f, theme.text, t.label);
    } else {
      list->AddLine(ImVec2(q, at), ImVec2(q, at + len), theme.axis, 1.0f);
      if (t.major) draw_text_aligned(list, labels, ImVec2(q, at + tl + p * 0.5f), 0.5f, 0, theme.text, t.label);
    }
  }
}

void draw_box(ImDrawList* list, const Rect& r, const Fonts& f, const Theme& theme) {
  list->AddRect(ImVec2(r.x0 - 0.5f, r.y0 - 0.5f), ImVec2(r.x1 + 0.5f, r.y1 + 0.5f), theme.axis, 0, 0,
                std::max(1.0f, f.scale));
}

// Legend of the points and arrows, right-aligned in the title line.
void draw_legend_line(ImDrawList* list, const ScalarMap& m, const Rect& title, const Fonts& f,
                      const Theme& theme) {
  const TextStyle style = label_style(f);
  const float y = 0.5f * (title.y0 + title.y1), gap = 14.0f * f.scale, dot = 4.0f * f.scale;
  float x = title.x1;
  auto entry = [&](const std::string& label, Color c, bool arrow) {
    if (label.empty()) return;
    x -= measure_text(style, label).x;
    draw_text_aligned(list, style, ImVec2(x, y), 0, 0.5f, theme.text, label);
    x -= 2 * dot + 4 * f.scale;
    if (arrow) {
      list->AddLine(ImVec2(x - 2 * dot, y), ImVec2(x + dot, y), to_imgui({40, 40, 40, 255}), 2 * f.scale);
      list->AddTriangleFilled(ImVec2(x + 2 * dot, y), ImVec2(x + dot, y - dot), ImVec2(x + dot, y + dot),
                              to_imgui({40, 40, 40, 255}));
      x -= 2 * dot;
    } else {
      list->AddCircleFilled(ImVec2(x + dot, y), dot, to_imgui(c));
    }
    x -= gap;
  };
  if (!m.arrows.x.empty()) entry(m.arrows.label, m.arrows.color, true);
  for (auto it = m.points.rbegin(); it != m.points.rend(); ++it)
    if (!it->x.empty()) entry(it->label, it->color, false);
}

void put(Image& img, int x, int y, const std::uint8_t* c) {
  std::uint8_t* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
  p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
}

void put_colour(Image& img, const Rect& clip, int x, int y, Color c) {
  if (x < int(clip.x0) || x >= int(clip.x1) || y < int(clip.y0) || y >= int(clip.y1)) return;
  const std::uint8_t rgb[3] = {c.r, c.g, c.b};
  put(img, x, y, rgb);
}

// A line of about 1.5 pixels, sampled every half pixel.
void line(Image& img, const Rect& clip, float xa, float ya, float xb, float yb, Color c) {
  const int steps = std::max(1, int(2.0f * std::hypot(xb - xa, yb - ya)));
  for (int s = 0; s <= steps; ++s) {
    const float t = float(s) / steps, x = xa + t * (xb - xa), y = ya + t * (yb - ya);
    put_colour(img, clip, int(std::floor(x)), int(std::floor(y)), c);
    put_colour(img, clip, int(std::floor(x + 0.5f)), int(std::floor(y + 0.5f)), c);
  }
}

void draw_arrows(Image& img, const ScalarMapGeometry& g, const MapArrows& a, float scale) {
  const float head = 4.0f * scale;
  for (size_t i = 0; i < a.x.size(); ++i) {
    if (!std::isfinite(a.ux[i]) || !std::isfinite(a.uz[i])) continue;
    const float x = g.x.to_pixel(a.x[i]), y = g.z.to_pixel(a.z[i]);
    float dx = float(a.ux[i] * a.pixels_per_unit), dy = -float(a.uz[i] * a.pixels_per_unit);
    float len = std::hypot(dx, dy);
    if (len < 0.5f) {
      put_colour(img, g.map, int(x), int(y), a.color);
      continue;
    }
    const float ex = x + dx, ey = y + dy, cx = dx / len, cy = dy / len, h = std::min(head, 0.5f * len);
    // a dark shadow one pixel down and right, so that the arrow reads on light colours too
    const Color shadow{30, 30, 30, 255};
    for (const auto& [o, col] : {std::pair<float, Color>{1.0f, shadow}, {0.0f, a.color}}) {
      line(img, g.map, x + o, y + o, ex + o, ey + o, col);
      line(img, g.map, ex + o, ey + o, ex + o - h * (cx + 0.5f * cy), ey + o - h * (cy - 0.5f * cx), col);
      line(img, g.map, ex + o, ey + o, ex + o - h * (cx - 0.5f * cy), ey + o - h * (cy + 0.5f * cx), col);
    }
  }
}

void draw_points(Image& img, const ScalarMapGeometry& g, const MapPoints& p) {
  for (size_t i = 0; i < p.x.size(); ++i) {
    const int x = int(std::floor(g.x.to_pixel(p.x[i]))), y = int(std::floor(g.z.to_pixel(p.z[i])));
    for (int dy = 0; dy < p.size; ++dy)
      for (int dx = 0; dx < p.size; ++dx) put_colour(img, g.map, x + dx - p.size / 2, y + dy - p.size / 2, p.color);
  }
}

std::string tick_label(double v) {
  char buf[48];
  const double a = std::abs(v);
  if (a >= 1e-2 && a < 1e4) {
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  const int e = int(std::floor(std::log10(a) + 1e-9));
  const double mantissa = v / std::pow(10.0, e);
  if (std::abs(mantissa - 1.0) < 1e-9) return "10^{" + std::to_string(e) + "}";
  std::snprintf(buf, sizeof buf, "%g×10^{%d}", mantissa, e);
  return buf;
}

}  // namespace

std::vector<Tick> colour_bar_ticks(const AxisMap& c, int target) {
  std::vector<Tick> ticks = nice_ticks(c.lo, c.hi, c.log, target);
  if (!c.log) return ticks;
  int labelled = 0;
  for (const Tick& t : ticks) labelled += t.major ? 1 : 0;
  if (labelled >= 3) return ticks;
  // a log bar of a few decades: 1, 2, 5 times the decades, labelled
  ticks.clear();
  for (int e = int(std::floor(std::log10(c.lo))); e <= int(std::ceil(std::log10(c.hi))); ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, e);
      if (v >= c.lo * (1 - 1e-9) && v <= c.hi * (1 + 1e-9)) ticks.push_back({v, true, tick_label(v)});
    }
  return ticks;
}

void colour_range(const ScalarMap& m, double& lo, double& hi) {
  double a = INFINITY, b = -INFINITY;
  for (double v : m.values)
    if (std::isfinite(v) && (!m.bar.log || v > 0)) a = std::min(a, v), b = std::max(b, v);
  if (!std::isfinite(a)) a = m.bar.log ? 0.1 : 0.0, b = m.bar.log ? 1.0 : 1.0;
  lo = std::isnan(m.bar.min) ? a : m.bar.min;
  hi = std::isnan(m.bar.max) ? b : m.bar.max;
  if (m.bar.log && !(lo > 0)) lo = hi * 1e-3;
  if (!(hi > lo)) hi = m.bar.log ? lo * 10 : lo + 1;
}

namespace {
// The colour axis with its ends' logarithms taken once: value -> entry 0..255, -1 for none.
struct ColourScale {
  double a, scale;
  bool log;
  explicit ColourScale(const AxisMap& c)
      : a(c.log ? std::log10(c.lo) : c.lo),
        scale(255.0 / ((c.log ? std::log10(c.hi) : c.hi) - a)),
        log(c.log) {}
  int operator()(double v) const {
    if (!std::isfinite(v) || (log && v <= 0)) return -1;
    const double f = ((log ? std::log10(v) : v) - a) * scale;
    return f <= 0.0 ? 0 : f >= 255.0 ? 255 : int(f + 0.5);
  }
};
}  // namespace

int colour_index(const AxisMap& c, double v) { return ColourScale(c)(v); }

ScalarMapGeometry scalar_map_geometry(const ScalarMap& m, int width, int height, const Fonts& f) {
  ScalarMapGeometry g;
  const float W = float(width), H = float(height), s = f.scale, p = pad(f), tl = tick_length(f);
  const float margin = std::floor(8 * s), gap = std::floor(12 * s), title_h = f.title->FontSize;
  const TextStyle labels = label_style(f);
  g.title = {margin, margin, W - margin, std::floor(margin + title_h * 1.5f)};
  const float top = g.title.y1 + p;
  const float bottom = H - margin - (title_h + p + f.label->FontSize + tl + p);
  float right = W - margin;
  if (has_profile(m)) {
    g.profile_outer = {std::floor(W * 0.77f), top - 2 * p, right, H - margin};
    right = g.profile_outer.x0 - gap;
  }
  // the bar: its strip, the tick labels, the vertical title
  const float bar_w = std::floor(18 * s);
  const float bar_labels = measure_text(labels, "−0.000").x;
  const float bar_x1 = right - (m.bar.title.empty() ? 0 : title_h + p) - bar_labels - tl - p;
  g.bar = {std::floor(bar_x1 - bar_w), top, std::floor(bar_x1), std::floor(bottom)};
  const float left = margin + (m.z_title.empty() ? 0 : title_h + p) + measure_text(labels, "−00").x + tl + p;
  g.map = {std::floor(left), std::floor(top), std::floor(g.bar.x0 - gap - p), std::floor(bottom)};
  g.x = {m.x0, m.x1, false, g.map.x0, g.map.x1};
  g.z = {m.z0, m.z1, false, g.map.y1, g.map.y0};
  double lo, hi;
  colour_range(m, lo, hi);
  g.colour = {lo, hi, m.bar.log, g.bar.y1, g.bar.y0};
  return g;
}

Image render_scalar_map(Renderer& r, const ScalarMap& m) {
  const Fonts& f = r.fonts();
  const Theme& theme = r.theme();
  const ScalarMapGeometry g = scalar_map_geometry(m, r.width(), r.height(), f);
  PanelGeometry pg;
  const Panel panel = side_panel(m);
  if (has_profile(m)) {  // the panel's z axis is the map's
    pg = layout_panel(panel, g.profile_outer, f);
    pg.plot.y0 = g.map.y0, pg.plot.y1 = g.map.y1;
    pg.y.p0 = g.map.y1, pg.y.p1 = g.map.y0;
  }
  auto controls = [&] {
    Canvas canvas("scalar_map", {0, 0, float(r.width()), float(r.height())});
    ImDrawList* list = canvas.get(16384);
    const TextStyle titles = title_style(f);
    draw_text_aligned(list, titles, ImVec2(g.title.x0 + 4 * f.scale, 0.5f * (g.title.y0 + g.title.y1)), 0,
                      0.5f, theme.text, m.title);
    draw_legend_line(list, m, g.title, f, theme);
    draw_box(list, g.map, f, theme);
    draw_box(list, g.bar, f, theme);
    const auto xt = nice_ticks(m.x0, m.x1, false, plot_parts::x_tick_target(g.map, f));
    const auto zt = nice_ticks(m.z0, m.z1, false, plot_parts::y_tick_target(g.map, f));
    list = canvas.get(8192);
    draw_ticks(list, xt, g.x, false, g.map.y1, 1.0f, f, theme);
    draw_ticks(list, zt, g.z, true, g.map.x0, -1.0f, f, theme);
    const auto ct = colour_bar_ticks(g.colour, g.colour.log ? plot_parts::log_tick_target(g.bar, f)
                                                            : plot_parts::y_tick_target(g.bar, f));
    list = canvas.get(8192);
    draw_ticks(list, ct, g.colour, true, g.bar.x1, 1.0f, f, theme);
    const float p = pad(f);
    if (!m.x_title.empty())
      draw_text_aligned(list, titles, ImVec2(0.5f * (g.map.x0 + g.map.x1), r.height() - std::floor(8 * f.scale)),
                        0.5f, 1.0f, theme.text, m.x_title);
    if (!m.z_title.empty())
      draw_text_vertical(list, titles, ImVec2(std::floor(8 * f.scale + f.title->FontSize / 2),
                                              0.5f * (g.map.y0 + g.map.y1)), theme.text, m.z_title);
    if (!m.bar.title.empty()) {
      const float bar_labels = measure_text(label_style(f), "−0.000").x;
      draw_text_vertical(list, titles,
                         ImVec2(std::floor(g.bar.x1 + tick_length(f) + p + bar_labels + p + f.title->FontSize / 2),
                                0.5f * (g.bar.y0 + g.bar.y1)), theme.text, m.bar.title);
    }
    if (has_profile(m)) {
      Canvas panel_canvas("scalar_map_profile", g.profile_outer);
      draw_panel(panel_canvas, panel, pg, f, theme);
    }
  };
  FrameData frame;  // the frame's own parts: its background only
  Image img = r.render(frame, Layout::Profiles, PointerInput{}, controls);
  const ColourMap& cmap = colour_map(m.colour_map);
  // the map, one value per pixel
  const int mx0 = int(g.map.x0), my0 = int(g.map.y0);
  const int w = std::min(m.nx, int(g.map.width())), h = std::min(m.nz, int(g.map.height()));
  const ColourScale scale(g.colour);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const int k = scale(m.values[size_t(j) * m.nx + i]);
      put(img, mx0 + i, my0 + j, k < 0 ? kNoValue : &cmap.rgb[size_t(k) * 3]);
    }
  // the bar, its value at each row's centre
  for (int y = int(g.bar.y0); y < int(g.bar.y1); ++y) {
    const double u = (g.bar.y1 - (y + 0.5)) / g.bar.height();
    const double v = g.colour.log ? g.colour.lo * std::pow(g.colour.hi / g.colour.lo, u)
                                  : g.colour.lo + u * (g.colour.hi - g.colour.lo);
    const int k = colour_index(g.colour, v);
    for (int x = int(g.bar.x0); x < int(g.bar.x1); ++x) put(img, x, y, &cmap.rgb[size_t(std::max(k, 0)) * 3]);
  }
  for (const MapPoints& p : m.points) draw_points(img, g, p);
  draw_arrows(img, g, m.arrows, f.scale);
  return img;
}

}  // namespace adl::render
