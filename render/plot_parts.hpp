#pragma once
// The parts that plot.cpp (panels) and plot_strip.cpp (the particle strip) are drawn
// from; not render's interface. Tick counts and sizes (plot_axes.cpp), lines and points
// (plot_lines.cpp), legend and notes (plot_legend.cpp), shaded bands (plot.cpp).
#include <vector>

#include <imgui.h>

#include "render/frame_data.hpp"
#include "render/plot.hpp"
#include "render/text.hpp"

namespace adl::render::plot_parts {

// How many labelled ticks fit along the plot (x, y linear, y log).
int x_tick_target(const Rect& plot, const Fonts& f);
int y_tick_target(const Rect& plot, const Fonts& f);
int log_tick_target(const Rect& plot, const Fonts& f);
float tick_length(const Fonts& f);
float pad(const Fonts& f);
TextStyle label_style(const Fonts& f);
TextStyle title_style(const Fonts& f);

void draw_series(Canvas& canvas, const Series& s, const PanelGeometry& g, const Fonts& f);
// The line (or point) of a series in its legend entry, from `left` over `length` pixels.
void draw_legend_sample(Canvas& canvas, const Series& s, ImVec2 left, float length,
                        const Fonts& f);
// Where the legend and the notes go (zero-sized when there are none): the place among the
// corners and edge middles that covers the least data; the notes stay clear of the legend.
Rect legend_box(const Panel& panel, const PanelGeometry& g, const Fonts& f);
Rect notes_box(const Panel& panel, const PanelGeometry& g, const Rect& legend, const Fonts& f);
// Draw them at g.legend and g.notes.
void draw_legend(Canvas& canvas, const Panel& panel, const PanelGeometry& g, const Fonts& f,
                 const Theme& theme);
void draw_notes(ImDrawList* list, const Panel& panel, const PanelGeometry& g, const Fonts& f,
                const Theme& theme);
// Bands along x over the plot's height (shading), clipped to the plot.
void draw_bands(Canvas& canvas, const std::vector<Interval>& bands, const AxisMap& x,
                const Rect& plot, ImU32 color);

}  // namespace adl::render::plot_parts
