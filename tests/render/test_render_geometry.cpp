// Geometry of rendered frames (real OSMesa rendering): particles land in their pixel
// column, curves colour their own panel only, axis text sits where the layout puts it.
// Each check also runs on a deliberately wrong frame, which must fail it.
#include <gtest/gtest.h>

#include "render/frame.hpp"
#include "tests/render/pixels.hpp"
#include "tests/render/sample_frames.hpp"

namespace adl::render {
namespace {
using testing::centroid_x;
using testing::count_pixels;
using testing::is_ink;
using testing::near_color;

Renderer& renderer() {
  static Renderer r(1280, 720);
  return r;
}

FrameData one_ion_at(double z) {
  FrameData f;
  f.particles.x.min = -8, f.particles.x.max = 8;
  f.particles.x.title = "z̃";
  f.particles.rows = {{"ions", palette::vermillion, {z}, {}, {}},
                      {"neutrals", palette::blue, {}, {}, {}}};
  return f;
}

// The ion row of the strip shows vermillion pixels centred on the column of z, and none
// farther than a marker's size from it.
bool ion_drawn_at(const Image& im, const StripGeometry& g, double z) {
  const Rect band = g.rows.at(0);
  auto ion = [](const uint8_t* p) { return near_color(p, palette::vermillion); };
  const double expected = g.x.to_pixel(z);
  const double found = centroid_x(im, band, ion);
  const long near = count_pixels(im, {float(expected - 6), band.y0, float(expected + 6), band.y1}, ion);
  const long all = count_pixels(im, band, ion);
  return std::isfinite(found) && std::fabs(found - expected) < 1.0 && near >= 12 && near == all;
}

TEST(RenderGeometry, ParticleLandsInItsPixelColumn) {
  for (double z : {-6.0, -2.5, 0.0, 3.25, 7.0}) {
    const FrameData f = one_ion_at(z);
    const FrameGeometry g = renderer().geometry(f, Layout::Particles);
    ASSERT_TRUE(g.has_strip);
    const Image& im = renderer().render(f, Layout::Particles);
    EXPECT_TRUE(ion_drawn_at(im, g.strip, z)) << "z = " << z;
    // The neutral row stays empty.
    EXPECT_EQ(count_pixels(im, g.strip.rows.at(1),
                           [](const uint8_t* p) { return near_color(p, palette::blue); }), 0);
  }
}

TEST(RenderGeometry, ShiftedParticleFailsTheColumnCheck) {
  const FrameGeometry g = renderer().geometry(one_ion_at(2.0), Layout::Particles);
  // A tenth of a z unit is about 7 pixels on a 1150-pixel strip spanning 16 units.
  const Image& im = renderer().render(one_ion_at(2.1), Layout::Particles);
  EXPECT_FALSE(ion_drawn_at(im, g.strip, 2.0));
}

FrameData three_curves(double y_shift = 0.0, size_t panels = 3, int points = 200) {
  FrameData f;
  const Color colors[] = {palette::blue, palette::green, palette::purple};
  for (size_t k = 0; k < panels; ++k) {
    Panel p;
    p.x.title = "z̃";
    p.y.title = k == 0 ? "B̃" : k == 1 ? "ρ̃" : "v_d";
    p.x.min = -8, p.x.max = 8;
    p.y.min = -1.5, p.y.max = 1.5;
    Series s;
    s.color = colors[k];
    for (int i = 0; i <= points; ++i) {
      const double z = -8 + 16.0 * i / points;
      s.x.push_back(z);
      s.y.push_back(std::sin(z / (k + 1)) + y_shift);
    }
    p.series = {s};
    f.panels.push_back(p);
  }
  return f;
}

// Curve k has its colour in panel k (on its own track) and in no other panel.
bool curve_in_own_panel(const Image& im, const FrameGeometry& g, size_t k, Color color) {
  auto hit = [&](const uint8_t* p) { return near_color(p, color); };
  for (size_t j = 0; j < g.panels.size(); ++j) {
    const long n = count_pixels(im, g.panels[j].plot, hit);
    if (j == k && n < long(g.panels[j].plot.width())) return false;
    if (j != k && n != 0) return false;
  }
  // On track: at several z the curve's pixel (within 2 px vertically) has its colour.
  const PanelGeometry& p = g.panels.at(k);
  for (double z : {-6.0, -1.0, 0.5, 4.0}) {
    const int x = int(p.x.to_pixel(z));
    const int y = int(p.y.to_pixel(std::sin(z / (k + 1))));
    bool found = false;
    for (int dy = -2; dy <= 2 && !found; ++dy) found = near_color(im.pixel(x, y + dy), color);
    if (!found) return false;
  }
  return true;
}

TEST(RenderGeometry, CurveColoursItsOwnPanelOnly) {
  const FrameData f = three_curves();
  for (Layout layout : {Layout::Profiles, Layout::PaperFig1, Layout::Full}) {
    const FrameGeometry g = renderer().geometry(f, layout);
    ASSERT_EQ(g.panels.size(), 3u);
    const Image& im = renderer().render(f, layout);
    EXPECT_TRUE(curve_in_own_panel(im, g, 0, palette::blue)) << layout_name(layout);
    EXPECT_TRUE(curve_in_own_panel(im, g, 1, palette::green)) << layout_name(layout);
    EXPECT_TRUE(curve_in_own_panel(im, g, 2, palette::purple)) << layout_name(layout);
  }
}

TEST(RenderGeometry, DenseCurvesAreSimplifiedButStayOnTrack) {
  // 200001 points a curve (far more than pixels) reach the same pixels.
  const FrameData f = three_curves(0.0, 3, 200000);
  const FrameGeometry g = renderer().geometry(f, Layout::Profiles);
  const Image& im = renderer().render(f, Layout::Profiles);
  EXPECT_TRUE(curve_in_own_panel(im, g, 0, palette::blue));
  EXPECT_TRUE(curve_in_own_panel(im, g, 1, palette::green));
  EXPECT_TRUE(curve_in_own_panel(im, g, 2, palette::purple));
}

TEST(RenderGeometry, ShiftedOrMissingCurveFailsThePanelCheck) {
  const FrameGeometry g = renderer().geometry(three_curves(), Layout::Profiles);
  {
    const Image& im = renderer().render(three_curves(0.3), Layout::Profiles);
    EXPECT_FALSE(curve_in_own_panel(im, g, 0, palette::blue));
  }
  {
    const Image& im = renderer().render(three_curves(0.0, 2), Layout::Profiles);
    EXPECT_FALSE(curve_in_own_panel(im, g, 2, palette::purple));
  }
}

// The x-axis title is centred under the plot, the y-axis title left of the tick labels,
// and the "0" tick label of x under its tick.
bool axis_text_where_expected(const Image& im, const PanelGeometry& p) {
  const float cx = 0.5f * (p.plot.x0 + p.plot.x1), cy = 0.5f * (p.plot.y0 + p.plot.y1);
  const Rect x_title{cx - 20, p.plot.y1 + 30, cx + 20, p.outer.y1};
  const Rect y_title{p.outer.x0, cy - 20, p.outer.x0 + 28, cy + 20};
  const float zero = p.x.to_pixel(0.0);
  const Rect zero_label{zero - 12, p.plot.y1 + 4, zero + 12, p.plot.y1 + 28};
  const double label_x = centroid_x(im, zero_label, is_ink);
  return count_pixels(im, x_title, is_ink) > 20 && count_pixels(im, y_title, is_ink) > 20 &&
         std::isfinite(label_x) && std::fabs(label_x - zero) < 1.5;
}

TEST(RenderGeometry, AxisLabelsPutTextWhereExpected) {
  const FrameData f = three_curves();
  const FrameGeometry g = renderer().geometry(f, Layout::Profiles);
  const Image& im = renderer().render(f, Layout::Profiles);
  for (const auto& p : g.panels) EXPECT_TRUE(axis_text_where_expected(im, p));
}

TEST(RenderGeometry, WrongAxesFailTheLabelCheck) {
  const FrameData good = three_curves();
  const FrameGeometry g = renderer().geometry(good, Layout::Profiles);
  FrameData untitled = good, shifted = good;
  for (auto& p : untitled.panels) p.x.title.clear(), p.y.title.clear();
  for (auto& p : shifted.panels) p.x.min = -7, p.x.max = 9;
  {
    const Image& im = renderer().render(untitled, Layout::Profiles);
    EXPECT_FALSE(axis_text_where_expected(im, g.panels[0]));
  }
  {
    const Image& im = renderer().render(shifted, Layout::Profiles);
    EXPECT_FALSE(axis_text_where_expected(im, g.panels[0]));
  }
}

TEST(RenderGeometry, ManyPointsSpillIntoFurtherDrawListsAndAllShow) {
  // 30000 points need more than one draw list's 64k vertices; points at both ends of
  // the series must appear.
  FrameData f;
  Panel p;
  p.x.min = 0, p.x.max = 1;
  p.y.min = 0, p.y.max = 1;
  Series s;
  s.style = SeriesStyle::Points;
  s.color = palette::vermillion;
  for (int i = 0; i < 30000; ++i) s.x.push_back(i / 29999.0), s.y.push_back(0.5);
  p.series = {s};
  f.panels = {p};
  const FrameGeometry g = renderer().geometry(f, Layout::PaperFig3);
  const Image& im = renderer().render(f, Layout::PaperFig3);
  const float y = g.panels[0].y.to_pixel(0.5);
  auto hit = [](const uint8_t* q) { return near_color(q, palette::vermillion); };
  const Rect& r = g.panels[0].plot;
  EXPECT_GT(count_pixels(im, {r.x0, y - 3, r.x0 + 20, y + 3}, hit), 30);
  EXPECT_GT(count_pixels(im, {r.x1 - 20, y - 3, r.x1, y + 3}, hit), 30);
  EXPECT_GT(count_pixels(im, {0.5f * (r.x0 + r.x1) - 10, y - 3, 0.5f * (r.x0 + r.x1) + 10, y + 3}, hit), 30);
}

TEST(RenderLayouts, UnknownLayoutNamesTheAllowedOnes) {
  try {
    parse_layout("fancy");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("profiles, particles, full, paper-fig1"), std::string::npos);
  }
  for (const auto& name : layout_names()) EXPECT_EQ(layout_name(parse_layout(name)), name);
}

TEST(RenderLayouts, EveryLayoutDrawsTheSampleFrame) {
  const FrameData f = testing::sample_frame();
  for (const auto& name : layout_names()) {
    const Image& im = renderer().render(f, parse_layout(name));
    ASSERT_EQ(im.rgba.size(), size_t(1280 * 720 * 4));
    // Something beyond the background is drawn, and every pixel is opaque.
    const long ink = count_pixels(im, {0, 0, 1280, 720}, is_ink);
    const long opaque = count_pixels(im, {0, 0, 1280, 720}, [](const uint8_t* p) { return p[3] == 255; });
    EXPECT_GT(ink, 1000) << name;
    EXPECT_EQ(opaque, 1280L * 720) << name;
  }
}

TEST(RenderFonts, MissingFontIsAClearError) {
  try {
    Renderer r(64, 64, {"/nonexistent/font.ttf"});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos);
  }
}

}  // namespace
}  // namespace adl::render
