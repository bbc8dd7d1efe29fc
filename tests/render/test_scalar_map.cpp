// The scalar map picture (render/scalar_map.hpp): the colour bar's values, the map's colours
// against the bar, tick labels, overlays and determinism (docs/maps2d.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>

#include "render/colormap.hpp"
#include "render/frame.hpp"
#include "render/scalar_map.hpp"
#include "tests/render/pixels.hpp"

namespace adl::render {
namespace {

constexpr int kW = 800, kH = 450;

// A map whose value rises linearly (or by decades) from left to right.
ScalarMap ramp(Renderer& r, bool log, double lo, double hi) {
  ScalarMap m;
  m.title = "ramp";
  m.x0 = 0, m.x1 = 10, m.z0 = -2, m.z1 = 2;
  m.x_title = "x", m.z_title = "z";
  m.bar.title = "q (unit)";
  m.bar.log = log;
  m.bar.min = lo, m.bar.max = hi;
  const ScalarMapGeometry g = scalar_map_geometry(m, r.width(), r.height(), r.fonts());
  m.nx = int(g.map.width()), m.nz = int(g.map.height());
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double u = (i + 0.5) / m.nx;
      m.values.push_back(log ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo));
    }
  return m;
}

// Colour distance to the nearest of the map's entries k - 1, k, k + 1.
int distance_to_entry(const std::uint8_t* p, const ColourMap& c, int k) {
  int best = 1 << 20;
  for (int q = std::max(0, k - 1); q <= std::min(255, k + 1); ++q) {
    const std::uint8_t* e = &c.rgb[size_t(q) * 3];
    best = std::min(best, std::abs(p[0] - e[0]) + std::abs(p[1] - e[1]) + std::abs(p[2] - e[2]));
  }
  return best;
}

double label_value(const std::string& s) {  // "0.5", "−2", "10^{-3}", "2×10^{-3}"
  std::string t = s;
  const std::string minus = "\xE2\x88\x92";
  for (size_t at; (at = t.find(minus)) != std::string::npos;) t.replace(at, minus.size(), "-");
  const size_t power = t.find("10^{");
  if (power == std::string::npos) return std::stod(t);
  const double e = std::stod(t.substr(power + 4));
  const size_t times = t.find("\xC3\x97");
  return (times == std::string::npos ? 1.0 : std::stod(t.substr(0, times))) * std::pow(10.0, e);
}

// At every labelled tick of the bar, the bar's pixel row has the colour of the tick's value,
// and the map's pixel whose value is the tick's has that colour too; the labels say the
// values. Linear and log bars (decades and the 1-2-5 ticks of a short log bar).
TEST(ScalarMap, ColourBarTicksShowTheirValuesColours) {
  Renderer r(kW, kH);
  for (const auto& [log, lo, hi] : {std::tuple{false, -0.3, 2.2}, std::tuple{true, 1e-4, 3.0},
                                    std::tuple{true, 0.15, 6.0}}) {
    const ScalarMap m = ramp(r, log, lo, hi);
    const ScalarMapGeometry g = scalar_map_geometry(m, kW, kH, r.fonts());
    const Image img = render_scalar_map(r, m);
    const ColourMap& cmap = colour_map(m.colour_map);
    const auto ticks = colour_bar_ticks(g.colour, 12);
    int labelled = 0;
    for (const Tick& t : ticks) {
      if (!t.major) continue;
      ++labelled;
      EXPECT_NEAR(label_value(t.label), t.value, 1e-9 * std::abs(t.value) + 1e-12) << t.label;
      const int k = colour_index(g.colour, t.value);
      const int y = int(std::floor(g.colour.to_pixel(t.value)));
      const int y_in = std::clamp(y, int(g.bar.y0), int(g.bar.y1) - 1);
      EXPECT_LE(distance_to_entry(img.pixel(int(0.5f * (g.bar.x0 + g.bar.x1)), y_in), cmap, k), 3)
          << "bar at tick " << t.label << " (log " << log << ")";
      // the map column holding that value (the ramp: value -> column)
      const double u = log ? std::log(t.value / lo) / std::log(hi / lo) : (t.value - lo) / (hi - lo);
      const int i = std::clamp(int(u * m.nx), 0, m.nx - 1);
      EXPECT_LE(distance_to_entry(img.pixel(int(g.map.x0) + i, int(g.map.y0) + m.nz / 2), cmap, k), 3)
          << "map at tick " << t.label;
    }
    EXPECT_GE(labelled, 3) << "log " << log << " range " << lo << ".." << hi;
  }
}

// A NaN pixel is the no-value grey, not a colour of the map; a point over the map lands on
// the pixel of its coordinates in its colour.
TEST(ScalarMap, NoValueAndPointsAreDrawnWhereTheyAre) {
  Renderer r(kW, kH);
  ScalarMap m = ramp(r, false, 0.0, 1.0);
  m.values[0] = std::nan("");
  MapPoints p{"ions", palette::vermillion, {2.5}, {1.0}, 1};
  m.points.push_back(p);
  const ScalarMapGeometry g = scalar_map_geometry(m, kW, kH, r.fonts());
  const Image img = render_scalar_map(r, m);
  const std::uint8_t* corner = img.pixel(int(g.map.x0), int(g.map.y0));
  EXPECT_EQ(corner[0], 214);
  EXPECT_EQ(corner[1], 214);
  const int px = int(std::floor(g.x.to_pixel(2.5))), pz = int(std::floor(g.z.to_pixel(1.0)));
  EXPECT_TRUE(testing::near_color(img.pixel(px, pz), palette::vermillion, 3));
}

TEST(ScalarMap, SameInputSamePixels) {
  Renderer r(kW, kH);
  const ScalarMap m = ramp(r, true, 1e-3, 1.0);
  const Image a = render_scalar_map(r, m);
  const Image b = render_scalar_map(r, m);
  EXPECT_EQ(a.rgba, b.rgba);
}

}  // namespace
}  // namespace adl::render
