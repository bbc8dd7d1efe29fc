#pragma once
// Plot panels and the particle strip, drawn into an ImGui draw list in pixel
// coordinates (y down): axes, nice ticks, tick labels, log scales, lines, dashes,
// points, shaded bands, legend, notes. The canvas in canvas.cpp, axes and ticks in
// plot_axes.cpp, lines and points in plot_lines.cpp, legend and notes in plot_legend.cpp,
// panels (and shading) in plot.cpp, the strip in plot_strip.cpp.
#include <string>
#include <vector>

#include <imgui.h>

#include "render/frame_data.hpp"
#include "render/text.hpp"

namespace adl::render {

struct Rect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// An opaque axis-aligned rectangle drawn before the ImGui pass by a scissored glClear:
// big fills cost next to nothing that way, where a blended textured quad costs
// milliseconds in a software rasteriser. They lie under everything ImGui draws.
struct SolidFill {
  Rect rect;
  ImU32 color;
};

// Draws one part of the frame into ImGui draw lists of an invisible window over area.
// ImGui's 16-bit indices allow 64k vertices per list: get() opens a further window (a
// new list, same clip rectangles) when a primitive would not fit.
class Canvas {
 public:
  // fills: where opaque rectangles go (see SolidFill); null draws them with ImGui.
  Canvas(std::string id, const Rect& area, std::vector<SolidFill>* fills = nullptr);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  ImDrawList* get(int vertices);
  void push_clip(const Rect& r);
  void pop_clip();
  // An opaque rectangle under everything drawn (whole pixels).
  void fill(const Rect& r, ImU32 color);

 private:
  void begin();
  std::string id_;
  Rect area_;
  std::vector<Rect> clips_;
  std::vector<SolidFill>* fills_;
  ImDrawList* list_ = nullptr;
  int lists_ = 0;
};

struct Theme {
  ImU32 frame_background, plot_background, axis, grid, text, muted_text, shade, mark,
      legend_background;
  static Theme light();
};

// Maps data values to pixels along one axis (linear or log10).
struct AxisMap {
  double lo = 0, hi = 1;  // data range
  bool log = false;
  float p0 = 0, p1 = 1;   // pixels of lo and hi
  float to_pixel(double v) const;
  bool valid(double v) const { return std::isfinite(v) && (!log || v > 0); }
};

struct Tick {
  double value;
  bool major;          // minor ticks carry no label
  std::string label;   // markup, e.g. "10^{-3}", "−2.5"
};

// Round 1-2-5 ticks inside [lo, hi] (linear), or decades with minor 2..9 ticks (log).
std::vector<Tick> nice_ticks(double lo, double hi, bool log, int target_count);
// Data range of an axis: the explicit one, else the data's (with a margin when linear).
void axis_range(const Axis& axis, const std::vector<const std::vector<double>*>& data, double& lo,
                double& hi);

struct PanelGeometry {
  Rect outer;    // the panel's cell
  Rect plot;     // the axes box
  AxisMap x, y;
  Rect legend, notes;  // zero-sized when the panel has none (placed clear of the data)
};
PanelGeometry layout_panel(const Panel& panel, const Rect& outer, const Fonts& fonts);
// Places the legend and the notes for the geometry's plot box (layout_panel does; again
// after the box is changed).
void place_legend_and_notes(const Panel& panel, PanelGeometry& geometry, const Fonts& fonts);
void draw_panel(Canvas& canvas, const Panel& panel, const PanelGeometry& geometry,
                const Fonts& fonts, const Theme& theme);

struct StripGeometry {
  Rect outer, plot;
  AxisMap x;
  std::vector<Rect> rows;  // one band per particle row
};
StripGeometry layout_strip(const ParticleStrip& strip, const Rect& outer, const Fonts& fonts);
void draw_strip(Canvas& canvas, const ParticleStrip& strip, const StripGeometry& geometry,
                const Fonts& fonts, const Theme& theme);

ImU32 to_imgui(Color c);

}  // namespace adl::render
