// Lines (solid, dashed; simplified to what the pixels show) and points of a series.
#include <algorithm>
#include <cmath>

#include "render/plot_parts.hpp"

namespace adl::render::plot_parts {

namespace {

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

}  // namespace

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

}  // namespace adl::render::plot_parts
