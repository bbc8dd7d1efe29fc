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

namespace {

// Marker kinds of the strip, also drawn in its key.
enum class Marker { Plain, Boundary, Bared, Escaped };

void draw_marker(ImDrawList* list, const Fonts& f, Marker kind, ImVec2 p, float radius, ImU32 color) {
  const ImU32 rim = to_imgui(palette::black);
  switch (kind) {
    case Marker::Plain: f.sprites.disc(list, p, radius, color); break;
    case Marker::Boundary: f.sprites.ring(list, p, radius, color); break;
    case Marker::Bared:
      f.sprites.disc(list, p, radius * 1.5f, to_imgui(palette::ion_bared));
      f.sprites.ring(list, p, radius * 1.5f + 1.0f, rim);
      break;
    case Marker::Escaped: {  // a diamond: a shape apart, not only a colour
      const float d = radius * 2.0f;
      const ImVec2 a(p.x, p.y - d), b(p.x + d, p.y), c(p.x, p.y + d), e(p.x - d, p.y);
      list->AddQuadFilled(a, b, c, e, to_imgui(palette::ion_escaped));
      list->AddQuad(a, b, c, e, rim, std::max(1.0f, f.scale));
      break;
    }
  }
}

Marker marker_of(uint8_t flags) {
  if (flags & kParticleEscaped) return Marker::Escaped;
  if (flags & kParticleBared) return Marker::Bared;
  if (flags & kParticleBoundary) return Marker::Boundary;
  return Marker::Plain;
}

}  // namespace

void draw_strip(Canvas& canvas, const ParticleStrip& strip, const StripGeometry& g,
                const Fonts& f, const Theme& theme) {
  const Rect& r = g.plot;
  ImDrawList* list = canvas.get(1024);
  canvas.fill(r, theme.plot_background);
  canvas.push_clip(r);
  draw_bands(canvas, strip.shaded, g.x, r, theme.shade);
  const float radius = 2.6f * f.scale;
  const TextStyle labels = label_style(f), titles = title_style(f);
  const float tl = tick_length(f), p = pad(f);
  ImVec2 followed(-1, -1);
  for (size_t ri = 0; ri < strip.rows.size(); ++ri) {
    const ParticleRow& row = strip.rows[ri];
    const Rect& band = g.rows[ri];
    const float mid = std::floor(0.5f * (band.y0 + band.y1)) + 0.5f;
    list = canvas.get(16);
    if (ri > 0) list->AddLine(ImVec2(r.x0, band.y0 + 0.5f), ImVec2(r.x1, band.y0 + 0.5f), theme.grid);
    // Markers spread over the band by a fixed pseudo-random offset of their id (else index),
    // so that dense regions show as dense and a particle keeps its height across frames.
    const float spread = 0.32f * band.height();
    auto row_y = [&](size_t i) {
      const long key = i < row.ids.size() ? row.ids[i] : long(i);
      uint32_t h = uint32_t(key) + 0x9E3779B9u;  // integer hash (a murmur3 finaliser)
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
    // Plain markers first, the marked kinds over them.
    for (int pass = 0; pass < 2; ++pass)
      for (size_t i = 0; i < row.z.size(); ++i) {
        if (!std::isfinite(row.z[i])) continue;
        const uint8_t flags = i < row.flags.size() ? row.flags[i] : 0;
        const Marker kind = marker_of(flags);
        if ((kind == Marker::Bared || kind == Marker::Escaped) != (pass == 1)) continue;
        const ImVec2 at(g.x.to_pixel(row.z[i]), row_y(i));
        list = canvas.get(64);
        draw_marker(list, f, kind, at, radius, color);
        if (flags & kParticleFollowed) followed = at;
      }
  }
  if (followed.x >= 0) {
    list = canvas.get(256);
    f.sprites.ring(list, followed, radius * 3.2f, to_imgui(palette::followed));
    list->AddLine(ImVec2(followed.x, r.y0), ImVec2(followed.x, followed.y - radius * 3.2f),
                  to_imgui(palette::followed), std::max(1.0f, f.scale));
  }
  // Counters in the bottom corners and the followed ion's label by its line, on backgrounds.
  for (int side = 0; side < 3; ++side) {
    const std::string& note =
        side == 0 ? strip.note_left : side == 1 ? strip.note_right : strip.followed_label;
    if (note.empty() || (side == 2 && followed.x < 0)) continue;
    const ImVec2 box = measure_text(labels, note);
    const bool flip = side == 2 && followed.x + p + box.x > r.x1 - p;
    const float x = side == 0 ? r.x0 + p
                    : side == 1 ? r.x1 - p - box.x
                    : flip ? followed.x - p - box.x : followed.x + p;
    // counters at the bottom corners (clear of the escaped ions' row), the label at the top
    const float y = side == 2 ? r.y0 + p * 0.5f : r.y1 - p * 0.5f - box.y;
    list = canvas.get(int(4 * note.size() + 16));
    list->AddRectFilled(ImVec2(x - p * 0.5f, y), ImVec2(x + box.x + p * 0.5f, y + box.y),
                        theme.legend_background, 2.0f * f.scale);
    draw_text(list, labels, ImVec2(std::floor(x), std::floor(y)),
              side == 2 ? to_imgui(palette::followed) : theme.text, note);
  }
  canvas.pop_clip();
  list = canvas.get(8192);
  list->AddRect(ImVec2(r.x0 - 0.5f, r.y0 - 0.5f), ImVec2(r.x1 + 0.5f, r.y1 + 0.5f), theme.axis);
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
    draw_text_aligned(list, titles, ImVec2(r.x0 + 0.2f * r.width(), r.y0 - p), 0.5f, 1.0f,
                      theme.text, strip.title);
  // Key of the marker kinds, right-aligned above the strip.
  struct KeyEntry {
    const char* label;
    Marker kind;
  };
  const KeyEntry keys[] = {
      {"boundary", Marker::Boundary}, {"bared ion", Marker::Bared}, {"escaped ion", Marker::Escaped}};
  float x = r.x1;
  const float y = std::floor(r.y0 - p - 0.5f * f.label->FontSize);
  for (int k = 2; k >= 0; --k) {
    const float w = measure_text(labels, keys[k].label).x;
    x -= w;
    draw_text_aligned(list, labels, ImVec2(x, y), 0, 0.5f, theme.muted_text, keys[k].label);
    const ImVec2 c(x - radius * 2.5f - 3 * f.scale, y);
    draw_marker(list, f, keys[k].kind, c, radius, theme.muted_text);
    x -= radius * 5 + 18 * f.scale;
  }
}

}  // namespace adl::render
