#pragma once
// A scalar field on pixels drawn as a map (the 2D layer's maps, docs/maps2d.md): colours from
// a perceptually uniform colour map (colormap.hpp), a colour bar with ticks, tick values and
// its title (name and unit), x and z axes with ticks and titles, optional points and arrows
// over the map, and a profile panel beside it whose vertical axis is the map's z.
// render/ knows no physics: values, ranges and labels come from the app. The text and axes
// are one Dear ImGui frame (frame.hpp); the map, the bar, the points and the arrows are then
// written into its pixels, one map value per pixel.
#include <string>
#include <vector>

#include "render/context.hpp"
#include "render/frame.hpp"
#include "render/frame_data.hpp"
#include "render/plot.hpp"

namespace adl::render {

struct ColourMap;

struct MapPoints {
  std::string label;  // legend entry
  Color color = palette::blue;
  std::vector<double> x, z;
  int size = 1;  // square of size x size pixels
};

struct MapArrows {
  std::string label;  // legend entry, e.g. "drift (→ = 1 ṽ_d)"
  Color color{255, 255, 255, 255};
  std::vector<double> x, z, ux, uz;  // tails and vectors
  double pixels_per_unit = 10.0;     // arrow length per unit of |u|
  double max_pixels = 1e9;           // longer arrows are drawn this long
};

struct ScalarMap {
  std::string title;
  int nx = 0, nz = 0;          // the map's pixels (scalar_map_geometry's map rectangle)
  std::vector<double> values;  // nx * nz, row 0 at the top; NaN: no value
  double x0 = 0, x1 = 1, z0 = 0, z1 = 1;  // data coordinates of the left, right, bottom, top edges
  std::string x_title, z_title;
  std::string colour_map = "viridis";
  Axis bar;  // title (name and unit), log, min and max (NaN: from the values)
  std::vector<MapPoints> points;
  MapArrows arrows;
  Panel profile;  // beside the map, y = z over [z0, z1]; without series there is none
};

struct ScalarMapGeometry {
  Rect title, map, bar, profile_outer;
  AxisMap x, z, colour;  // colour: the bar's value -> pixel row
};

// Where the parts go in a width x height frame (the map's pixel size is map.width() x
// map.height()); the colour axis's range is set from m (its values where NaN).
ScalarMapGeometry scalar_map_geometry(const ScalarMap& m, int width, int height, const Fonts& f);
// The colour bar's range: bar.min/max, else the finite values' (positive ones on a log bar).
void colour_range(const ScalarMap& m, double& lo, double& hi);
// Index into the colour map (0..255) of value v on the colour axis; -1 for no colour (NaN,
// or v <= 0 on a log axis).
int colour_index(const AxisMap& colour, double v);

// The colour bar's ticks: nice_ticks, and on a log bar with fewer than three labelled
// decades 1, 2 and 5 times the decades, labelled.
std::vector<Tick> colour_bar_ticks(const AxisMap& colour, int target);

// Draws the map with r (its size is the frame's) and returns the picture.
Image render_scalar_map(Renderer& r, const ScalarMap& m);

}  // namespace adl::render
