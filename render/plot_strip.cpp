// The particle strip: a row of markers per species along z, trails, the key of the markers.
#include <algorithm>
#include <cmath>

#include "render/plot.hpp"
#include "render/plot_parts.hpp"

namespace adl::render {

using namespace plot_parts;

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
