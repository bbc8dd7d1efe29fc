#include "render/plot.hpp"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace adl::render {

Color palette::cycle(size_t i) {
  static const Color colors[] = {blue, vermillion, green, purple, orange, sky, black};
  return colors[i % (sizeof(colors) / sizeof(colors[0]))];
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

float AxisMap::to_pixel(double v) const {
  const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
  const double u = ((log ? std::log10(v) : v) - a) / (b - a);
  return float(p0 + u * (p1 - p0));
}

namespace {

const char* kMinus = "\xE2\x88\x92";  // U+2212

std::string with_minus(std::string s) {
  if (!s.empty() && s[0] == '-') s = kMinus + s.substr(1);
  return s;
}

std::string format_fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) s = "0";
  return with_minus(s);
}

std::string format_power(int exponent) {
  return "10^{" + with_minus(std::to_string(exponent)) + "}";
}

// v = m 10^k written as "m×10^{k}" (m may be 1: "10^{k}").
std::string format_scientific(double v, int exponent, int decimals) {
  if (v == 0) return "0";
  const double m = v / std::pow(10.0, exponent);
  if (std::fabs(std::fabs(m) - 1.0) < 1e-9) return (m < 0 ? kMinus : "") + format_power(exponent);
  return format_fixed(m, decimals) + "\xC3\x97" + format_power(exponent);  // U+00D7
}

std::vector<Tick> linear_ticks(double lo, double hi, int target) {
  std::vector<Tick> ticks;
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return ticks;
  // The finest 1-2-2.5-5 step that gives at most target ticks.
  target = std::max(target, 2);
  const int k0 = int(std::floor(std::log10(span))) - 3;
  double step = 0, step_m = 0;
  int decimals = 0, step_k = 0;
  for (int k = k0; k <= k0 + 6 && step == 0; ++k) {
    const double base = std::pow(10.0, k);
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const double candidate = m * base;
      const long count = long(std::floor(hi / candidate + 1e-9) - std::ceil(lo / candidate - 1e-9)) + 1;
      if (count <= target) {
        step = candidate, step_m = m, step_k = k;
        decimals = std::max(0, -k + (m == 2.5 ? 1 : 0));
        break;
      }
    }
  }
  if (step == 0) return ticks;
  const double largest = std::max(std::fabs(lo), std::fabs(hi));
  const int magnitude = int(std::floor(std::log10(largest)));
  const bool scientific = largest >= 1e5 || largest < 1e-3;
  const long first = long(std::ceil(lo / step - 1e-9));
  const long last = long(std::floor(hi / step + 1e-9));
  for (long i = first; i <= last; ++i) {
    // i m 10^k, divided rather than multiplied by 10^-k so that 0.6 is exactly 6 / 10.
    const double v = step_k >= 0 ? i * step_m * std::pow(10.0, step_k) : i * step_m / std::pow(10.0, -step_k);
    const std::string label =
        scientific ? format_scientific(v, magnitude, std::max(0, magnitude - int(std::floor(std::log10(step)))))
                   : format_fixed(v, decimals);
    ticks.push_back({v, true, label});
    // Minor ticks: halves of the major step.
    if (i < last) ticks.push_back({v + step / 2, false, ""});
  }
  return ticks;
}

std::vector<Tick> log_ticks(double lo, double hi, int target) {
  const int a = int(std::floor(std::log10(lo) + 1e-9)), b = int(std::ceil(std::log10(hi) - 1e-9));
  if (b - a < 2) {  // less than about a decade: linear ticks placed on the log axis
    std::vector<Tick> ticks = linear_ticks(lo, hi, target);
    ticks.erase(std::remove_if(ticks.begin(), ticks.end(), [](const Tick& t) { return t.value <= 0; }),
                ticks.end());
    return ticks;
  }
  const int every = std::max(1, int(std::ceil(double(b - a) / std::max(1, target))));
  std::vector<Tick> ticks;
  for (int e = a; e <= b; ++e) {
    const double decade = std::pow(10.0, e);
    if (decade >= lo * (1 - 1e-9) && decade <= hi * (1 + 1e-9))
      ticks.push_back({decade, e % every == 0, e % every == 0 ? format_power(e) : ""});
    if (every == 1)
      for (int m = 2; m <= 9; ++m) {
        const double v = m * decade;
        if (v >= lo && v <= hi) ticks.push_back({v, false, ""});
      }
  }
  return ticks;
}

// At most one labelled tick per 70 (x) or 50 (y) pixels at 720 rows.
int x_tick_target(const Rect& plot, const Fonts& f) {
  return std::clamp(int(plot.width() / (70.0f * f.scale)), 3, 10);
}
int y_tick_target(const Rect& plot, const Fonts& f) {
  return std::clamp(int(plot.height() / (50.0f * f.scale)), 3, 8);
}
// Decade labels are short: allow them closer.
int log_tick_target(const Rect& plot, const Fonts& f) {
  return std::clamp(int(plot.height() / (32.0f * f.scale)), 3, 12);
}

float tick_length(const Fonts& f) { return 6.0f * f.scale; }
float pad(const Fonts& f) { return 6.0f * f.scale; }

TextStyle label_style(const Fonts& f) { return {f.label, f.small}; }
TextStyle title_style(const Fonts& f) { return {f.title, f.small}; }

// Sleeve simplification (Zhao & Saalfeld 1997) in one pass: a run of points becomes one
// segment while every point of the run stays within a quarter pixel of it. Visually
// lossless; a software rasteriser pays per triangle, and dense curves have many more
// points than pixels.
void simplify(std::vector<ImVec2>& pts) {
  constexpr float kTolerance = 0.25f;
  constexpr float kPi = 3.14159265f;
  if (pts.size() < 3) return;
  std::vector<ImVec2> out;
  out.reserve(pts.size());
  out.push_back(pts.front());
  ImVec2 anchor = pts.front();
  float reference = 0, lo = 0, hi = 0;  // window of directions, relative to reference
  bool open = false;                   // a window exists (some point is past the tolerance)
  auto relative = [&](float angle) {
    float d = angle - reference;
    while (d > kPi) d -= 2 * kPi;
    while (d < -kPi) d += 2 * kPi;
    return d;
  };
  auto start_window = [&](ImVec2 p) {
    const float dx = p.x - anchor.x, dy = p.y - anchor.y, d = std::hypot(dx, dy);
    open = d > kTolerance;
    if (!open) return;
    reference = std::atan2(dy, dx);
    const float half = std::asin(kTolerance / d);
    lo = -half, hi = half;
  };
  for (size_t i = 1; i < pts.size(); ++i) {
    const ImVec2 p = pts[i];
    const float dx = p.x - anchor.x, dy = p.y - anchor.y, d = std::hypot(dx, dy);
    if (d <= kTolerance) continue;
    if (!open) {
      start_window(p);
      continue;
    }
    const float direction = relative(std::atan2(dy, dx));
    if (direction < lo || direction > hi) {
      anchor = pts[i - 1];  // the run ends at the previous point
      out.push_back(anchor);
      start_window(p);
      continue;
    }
    const float half = std::asin(kTolerance / d);
    lo = std::max(lo, direction - half);
    hi = std::min(hi, direction + half);
  }
  out.push_back(pts.back());
  pts.swap(out);
}

// Pixel polylines of a series, split where a value cannot be drawn (NaN, <= 0 on log).
std::vector<std::vector<ImVec2>> polylines(const Series& s, const AxisMap& x, const AxisMap& y) {
  std::vector<std::vector<ImVec2>> lines(1);
  const size_t n = std::min(s.x.size(), s.y.size());
  const float left = std::min(x.p0, x.p1), right = std::max(x.p0, x.p1);
  std::vector<float> px(n, NAN);
  for (size_t i = 0; i < n; ++i)
    if (x.valid(s.x[i]) && y.valid(s.y[i])) px[i] = x.to_pixel(s.x[i]);
  auto inside = [&](size_t i) { return i < n && px[i] >= left && px[i] <= right; };
  for (size_t i = 0; i < n; ++i) {
    // Keep the points in the x range and their neighbours (the line runs to the edge).
    const bool keep = std::isfinite(px[i]) && (inside(i) || (i > 0 && inside(i - 1)) || inside(i + 1));
    if (!keep) {
      if (!lines.back().empty()) lines.emplace_back();
      continue;
    }
    lines.back().push_back(ImVec2(px[i], y.to_pixel(s.y[i])));
  }
  for (auto& l : lines) simplify(l);
  return lines;
}

// Vertices of an anti-aliased polyline of n points (ImGui's thick-line worst case).
int polyline_vertices(size_t n) { return int(4 * n + 8); }

void add_polyline(Canvas& canvas, const std::vector<ImVec2>& pts, ImU32 color, float width) {
  // Chunks that each fit a draw list, overlapping by one point.
  const size_t chunk = 8000;
  for (size_t start = 0; start + 1 < pts.size(); start += chunk) {
    const size_t n = std::min(chunk + 1, pts.size() - start);
    canvas.get(polyline_vertices(n))->AddPolyline(pts.data() + start, int(n), color, 0, width);
  }
}

void draw_dashed(Canvas& canvas, const std::vector<ImVec2>& pts, ImU32 color, float width,
                 float dash, float gap) {
  float phase = 0;  // distance into the current dash+gap period
  std::vector<ImVec2> on;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    ImVec2 a = pts[i];
    const ImVec2 b = pts[i + 1];
    float len = std::hypot(b.x - a.x, b.y - a.y);
    while (len > 0) {
      const bool drawing = phase < dash;
      const float left = drawing ? dash - phase : dash + gap - phase;
      const float stepped = std::min(left, len);
      const float t = stepped / len;
      const ImVec2 c(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
      if (drawing) {
        if (on.empty()) on.push_back(a);
        on.push_back(c);
      }
      phase += stepped;
      len -= stepped;
      a = c;
      if (phase >= dash && !on.empty()) {
        add_polyline(canvas, on, color, width);
        on.clear();
      }
      if (phase >= dash + gap) phase = 0;
    }
  }
  if (on.size() > 1) add_polyline(canvas, on, color, width);
}

// Whole-pixel widths let ImGui draw anti-aliased lines from its baked line texture
// (2 triangles a segment instead of 6).
float line_width(float width, const Fonts& f) { return std::max(1.0f, std::round(width * f.scale)); }

void draw_series(Canvas& canvas, const Series& s, const PanelGeometry& g, const Fonts& f) {
  const ImU32 color = to_imgui(s.color);
  const float width = s.style == SeriesStyle::Points ? s.width * f.scale : line_width(s.width, f);
  if (s.style == SeriesStyle::Points) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 0; i < n; ++i) {
      if (!g.x.valid(s.x[i]) || !g.y.valid(s.y[i])) continue;
      const ImVec2 p(g.x.to_pixel(s.x[i]), g.y.to_pixel(s.y[i]));
      ImDrawList* list = canvas.get(64);
      f.sprites.disc(list, p, width, color);
      if (i < s.flags.size() && (s.flags[i] & kPointHighlight))
        f.sprites.ring(list, p, width + 2.5f * f.scale, IM_COL32(0, 0, 0, 255));
    }
    return;
  }
  for (const auto& line : polylines(s, g.x, g.y)) {
    if (line.size() < 2) continue;
    if (s.style == SeriesStyle::Dashed)
      draw_dashed(canvas, line, color, width, 9.0f * f.scale, 6.0f * f.scale);
    else
      add_polyline(canvas, line, color, width);
  }
}

void draw_legend_sample(Canvas& canvas, const Series& s, ImVec2 left, float length,
                        const Fonts& f) {
  ImDrawList* list = canvas.get(256);
  const ImU32 color = to_imgui(s.color);
  const float width = s.style == SeriesStyle::Points ? s.width * f.scale : line_width(s.width, f);
  if (s.style == SeriesStyle::Points) {
    f.sprites.disc(list, ImVec2(left.x + length / 2, left.y), width, color);
  } else if (s.style == SeriesStyle::Dashed) {
    draw_dashed(canvas, {left, ImVec2(left.x + length, left.y)}, color, width, 9.0f * f.scale,
                6.0f * f.scale);
  } else {
    list->AddLine(left, ImVec2(left.x + length, left.y), color, width);
  }
}

// A box of text lines (notes) or legend entries anchored at a corner of the plot.
ImVec2 corner_origin(const Rect& plot, Corner corner, ImVec2 box, float inset) {
  const bool right = corner == Corner::TopRight || corner == Corner::BottomRight;
  const bool bottom = corner == Corner::BottomRight || corner == Corner::BottomLeft;
  return ImVec2(right ? plot.x1 - inset - box.x : plot.x0 + inset,
                bottom ? plot.y1 - inset - box.y : plot.y0 + inset);
}

// Returns the legend's box (zero-sized when there is none).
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

bool overlap(const Rect& a, const Rect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// Notes go to their corner, or below (above) the legend when the two would overlap.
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

std::vector<Tick> nice_ticks(double lo, double hi, bool log, int target_count) {
  if (lo > hi) std::swap(lo, hi);
  if (log) return (lo > 0) ? log_ticks(lo, hi, target_count) : std::vector<Tick>{};
  return linear_ticks(lo, hi, target_count);
}

void axis_range(const Axis& axis, const std::vector<const std::vector<double>*>& data, double& lo,
                double& hi) {
  double a = INFINITY, b = -INFINITY;
  for (const auto* values : data)
    for (double v : *values)
      if (std::isfinite(v) && (!axis.log || v > 0)) a = std::min(a, v), b = std::max(b, v);
  if (!std::isfinite(a)) a = axis.log ? 0.1 : 0.0, b = axis.log ? 10.0 : 1.0;
  if (a == b) {
    const double d = axis.log ? 0 : (a == 0 ? 1.0 : std::fabs(a) * 0.1);
    a = axis.log ? a / 2 : a - d;
    b = axis.log ? b * 2 : b + d;
  }
  if (axis.log) {
    const double m = std::pow(b / a, 0.04);
    a /= m, b *= m;
  } else {
    const double m = 0.04 * (b - a);
    a -= m, b += m;
  }
  lo = std::isnan(axis.min) ? a : axis.min;
  hi = std::isnan(axis.max) ? b : axis.max;
  if (axis.log && lo <= 0) lo = hi / 1e6;
  if (!(hi > lo)) hi = lo + (axis.log ? lo : 1.0);
}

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
  return g;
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
  const Rect legend = draw_legend(canvas, panel, r, f, theme);
  draw_notes(canvas.get(4096), panel, r, legend, f, theme);
}

StripGeometry layout_strip(const ParticleStrip& strip, const Rect& outer, const Fonts& f) {
  StripGeometry g;
  g.outer = outer;
  std::vector<const std::vector<double>*> zs;
  for (const auto& row : strip.rows) zs.push_back(&row.z);
  Axis x = strip.x;
  x.log = false;
  axis_range(x, zs, g.x.lo, g.x.hi);
  const TextStyle labels = label_style(f);
  float label_w = 0;
  for (const auto& row : strip.rows) label_w = std::max(label_w, measure_text(labels, row.label).x);
  const float p = pad(f);
  const float top = strip.title.empty() ? 2 * p : f.title->FontSize + 2 * p;
  const float bottom = p + (strip.x.title.empty() ? 0 : f.title->FontSize + p) +
                       f.label->FontSize + tick_length(f) + p;
  const float right = 3 * p + 0.5f * measure_text(labels, "0.000").x;
  g.plot = {std::floor(outer.x0 + 2 * p + label_w + p), std::floor(outer.y0 + top),
            std::floor(outer.x1 - right), std::floor(outer.y1 - bottom)};
  g.x.p0 = g.plot.x0;
  g.x.p1 = g.plot.x1;
  const size_t n = std::max<size_t>(1, strip.rows.size());
  const float h = g.plot.height() / n;
  for (size_t i = 0; i < strip.rows.size(); ++i)
    g.rows.push_back({g.plot.x0, std::floor(g.plot.y0 + i * h), g.plot.x1,
                      std::floor(g.plot.y0 + (i + 1) * h)});
  return g;
}

void draw_strip(Canvas& canvas, const ParticleStrip& strip, const StripGeometry& g,
                const Fonts& f, const Theme& theme) {
  const Rect& r = g.plot;
  ImDrawList* list = canvas.get(1024);
  canvas.fill(r, theme.plot_background);
  canvas.push_clip(r);
  draw_bands(canvas, strip.shaded, g.x, r, theme.shade);
  const float radius = 2.6f * f.scale;
  const ImU32 highlight = to_imgui(palette::orange), escaped = to_imgui(palette::purple);
  for (size_t ri = 0; ri < strip.rows.size(); ++ri) {
    const ParticleRow& row = strip.rows[ri];
    const Rect& band = g.rows[ri];
    const float mid = std::floor(0.5f * (band.y0 + band.y1)) + 0.5f;
    list = canvas.get(16);
    if (ri > 0) list->AddLine(ImVec2(r.x0, band.y0 + 0.5f), ImVec2(r.x1, band.y0 + 0.5f), theme.grid);
    // Markers spread over the band by a fixed pseudo-random offset of their index, so that
    // dense regions show as dense (the offset does not depend on the data).
    const float spread = 0.32f * band.height();
    auto row_y = [&](size_t i) {
      uint32_t h = uint32_t(i) + 0x9E3779B9u;  // integer hash (a murmur3 finaliser)
      h ^= h >> 16, h *= 0x85EBCA6Bu, h ^= h >> 13, h *= 0xC2B2AE35u, h ^= h >> 16;
      return std::floor(mid + spread * (float(h % 1001u) / 500.0f - 1.0f));
    };
    const ImU32 color = to_imgui(row.color);
    // Trails first, under the markers.
    for (size_t i = 0; i < row.trails.size() && i < row.z.size(); ++i) {
      const auto& trail = row.trails[i];
      const float y = row_y(i);
      for (size_t k = 0; k < trail.size(); ++k) {
        if (!std::isfinite(trail[k])) continue;
        const float age = float(k + 1) / float(trail.size() + 1);  // 0 old .. 1 new
        const ImU32 c = IM_COL32(30, 30, 30, int(60 + 160 * age));  // dark, distinct from the rows
        const float x = g.x.to_pixel(trail[k]);
        const float next = k + 1 < trail.size() ? g.x.to_pixel(trail[k + 1]) : g.x.to_pixel(row.z[i]);
        list = canvas.get(64);
        list->AddLine(ImVec2(x, y), ImVec2(next, y), c, std::max(1.0f, std::round(2.0f * f.scale)));
        f.sprites.disc(list, ImVec2(x, y), radius * 0.8f, c);
      }
    }
    for (size_t i = 0; i < row.z.size(); ++i) {
      if (!std::isfinite(row.z[i])) continue;
      const uint8_t flags = i < row.flags.size() ? row.flags[i] : 0;
      const ImVec2 p(g.x.to_pixel(row.z[i]), row_y(i));
      list = canvas.get(64);
      if (flags & kParticleBoundary) {
        f.sprites.ring(list, p, radius, color);
      } else if (flags & (kParticleBared | kParticleEscaped)) {
        const ImU32 c = (flags & kParticleEscaped) ? escaped : highlight;
        f.sprites.disc(list, p, radius * 1.5f, c);
        f.sprites.ring(list, p, radius * 1.5f + 1.0f, IM_COL32(0, 0, 0, 255));
      } else {
        f.sprites.disc(list, p, radius, color);
      }
    }
  }
  canvas.pop_clip();
  list = canvas.get(8192);
  list->AddRect(ImVec2(r.x0 - 0.5f, r.y0 - 0.5f), ImVec2(r.x1 + 0.5f, r.y1 + 0.5f), theme.axis);
  const TextStyle labels = label_style(f), titles = title_style(f);
  const float tl = tick_length(f), p = pad(f);
  for (size_t ri = 0; ri < strip.rows.size(); ++ri) {
    const Rect& band = g.rows[ri];
    draw_text_aligned(list, labels, ImVec2(r.x0 - p, 0.5f * (band.y0 + band.y1)), 1.0f, 0.5f,
                      to_imgui(strip.rows[ri].color), strip.rows[ri].label);
  }
  for (const auto& t : nice_ticks(g.x.lo, g.x.hi, false, x_tick_target(r, f))) {
    const float x = std::floor(g.x.to_pixel(t.value)) + 0.5f;
    list->AddLine(ImVec2(x, r.y1), ImVec2(x, r.y1 + (t.major ? tl : tl * 0.55f)), theme.axis);
    if (t.major)
      draw_text_aligned(list, labels, ImVec2(x, r.y1 + tl + p * 0.5f), 0.5f, 0, theme.text, t.label);
  }
  if (!strip.x.title.empty())
    draw_text_aligned(list, titles, ImVec2(0.5f * (r.x0 + r.x1), g.outer.y1 - p), 0.5f, 1.0f,
                      theme.text, strip.x.title);
  if (!strip.title.empty())
    draw_text_aligned(list, titles, ImVec2(0.5f * (r.x0 + r.x1), r.y0 - p), 0.5f, 1.0f, theme.text,
                      strip.title);
  // Key of the marker kinds, right-aligned above the strip.
  struct KeyEntry {
    const char* label;
    int kind;  // 0 hollow, 1 bared, 2 escaped
  };
  const KeyEntry keys[] = {{"boundary", 0}, {"bared ion", 1}, {"escaped ion", 2}};
  float x = r.x1;
  const float y = r.y0 - p - 0.5f * f.label->FontSize;
  for (int k = 2; k >= 0; --k) {
    const float w = measure_text(labels, keys[k].label).x;
    x -= w;
    draw_text_aligned(list, labels, ImVec2(x, y), 0, 0.5f, theme.muted_text, keys[k].label);
    const ImVec2 c(x - radius * 2.5f - 3 * f.scale, y);
    if (keys[k].kind == 0)
      f.sprites.ring(list, c, radius, theme.muted_text);
    else {
      f.sprites.disc(list, c, radius * 1.5f, keys[k].kind == 1 ? highlight : escaped);
      f.sprites.ring(list, c, radius * 1.5f + 1.0f, IM_COL32(0, 0, 0, 255));
    }
    x -= radius * 5 + 18 * f.scale;
  }
}

}  // namespace adl::render
