// The ion-escape debugger and the frames' honesty (issue 15, items 3 and 4): escape books,
// trails across an escape, the escaped ions' flight, the follower, markers apart in colour,
// the HUD's margin and steady rows, legends clear of the data, one meaning per shading,
// the flux budget, plain names through the markup. Headless frames, pixel checks.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "app/pictures/ion_tracker.hpp"
#include "app/pictures/profile_frames.hpp"
#include "app/pictures/sph_frame.hpp"
#include "render/frame.hpp"
#include "render/text.hpp"
#include "solver/sph/sph_solver.hpp"
#include "tests/render/pixels.hpp"

namespace adl::app {
namespace {

using render::testing::count_pixels;
using render::testing::is_ink;
using render::testing::near_color;

// The ion-escape scene's parameters (scenes/ion_escape.lua): eps' = 0, cloud edge 3 z_inf.
Params escape_params() {
  Params p;
  p.set("ion_c_prime", 0.0);
  p.set("sph_cloud_edge", 3.0);
  p.set("sph_particles", 600L);
  return p;
}

// One run of the scene, shared: frames at t~ = 0.05 k, k = 0..10, through one tracker.
struct EscapeRun {
  Params params = escape_params();
  sph::SphSolver solver{params};
  IonTracker tracker;
  std::vector<render::FrameData> frames;
  long first_escaped_id = -1;
  EscapeRun() {
    const Profile initial = solver.profile();
    const Diagnostics first = solver.diagnostics();
    for (int k = 0; k <= 10; ++k) {
      solver.advance_to(0.05 * k);
      if (k == 0) {
        frames.push_back(sph_frame(solver, params, params.tilde_units(), false, {}, initial,
                                   first, {}, &tracker));
        continue;
      }
      if (first_escaped_id < 0 && !solver.bared_events().empty())
        first_escaped_id = solver.bared_events().front().id;
      frames.push_back(sph_frame(solver, params, params.tilde_units(), false, {}, initial, first,
                                 {}, &tracker));
    }
  }
};
const EscapeRun& run() {
  static const std::unique_ptr<EscapeRun> r = std::make_unique<EscapeRun>();
  return *r;
}

TEST(IonEscape, CountersOnTheStripEqualTheSolversEscapeBooks) {
  const EscapeRun& r = run();
  const EscapeBooks b = escape_books(r.solver.bared_events());
  EXPECT_EQ(b.total(), r.solver.escaped());
  const Diagnostics d = r.solver.diagnostics();
  constexpr double kFluxTolerance = 1e-12;  // the same sum in another order
  EXPECT_NEAR(b.flux_left + b.flux_right, d.get("flux_escaped"),
              kFluxTolerance * std::max(1.0, d.get("flux_escaped")));
  const render::FrameData& f = r.frames.back();
  EXPECT_EQ(f.particles.note_left, "← " + std::to_string(b.left) + " escaped");
  EXPECT_EQ(f.particles.note_right, std::to_string(b.right) + " escaped →");
  // The history panels end at the same counts.
  ASSERT_GE(f.panels.size(), 5u);
  EXPECT_EQ(f.panels[3].title, "ions escaped");
  EXPECT_DOUBLE_EQ(f.panels[3].series[0].y.back(), double(b.right));
  EXPECT_DOUBLE_EQ(f.panels[3].series[1].y.back(), double(b.left));
}

TEST(IonEscape, TheScenesFramesShowAtLeastTenEscapedIons) {
  const render::ParticleRow& ions = run().frames.back().particles.rows.at(0);
  long drawn = 0;
  for (size_t i = 0; i < ions.z.size(); ++i)
    drawn += (ions.flags[i] & render::kParticleEscaped) && std::fabs(ions.z[i]) <= 8.0;
  EXPECT_GE(run().solver.escaped(), 10);
  EXPECT_GE(drawn, 10);
}

TEST(IonEscape, EscapedIonsFlyOnOutwardWithTheirExitVelocity) {
  sph::BaredEvent out{1.0, 10, 7, 5.0, 2.0, 0.1};
  EXPECT_DOUBLE_EQ(ballistic_z(out, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(ballistic_z(out, 1.5), 6.0);
  sph::BaredEvent left{1.0, 10, 8, -5.0, -3.0, 0.1};
  EXPECT_DOUBLE_EQ(ballistic_z(left, 2.0), -8.0);
  sph::BaredEvent inward{1.0, 10, 9, 5.0, -1.0, 0.1};  // an inward velocity counts as none
  EXPECT_DOUBLE_EQ(ballistic_z(inward, 3.0), 5.0);
  // The solver keeps an outward exit velocity for the events of the scene.
  for (const auto& e : run().solver.bared_events()) EXPECT_GT(e.v_tilde * e.z_tilde, 0.0) << e.id;
}

TEST(IonEscape, TrailsSurviveAnEscapeKeyedByTheIonsId) {
  const EscapeRun& r = run();
  ASSERT_GE(r.first_escaped_id, 0);
  // In a frame after its escape the ion is an escaped marker whose trail holds the positions
  // it had in the layer before, and it lies outward of them all.
  const render::ParticleRow& ions = r.frames[2].particles.rows.at(0);
  bool found = false;
  for (size_t i = 0; i < ions.ids.size(); ++i) {
    if (ions.ids[i] != r.first_escaped_id) continue;
    found = true;
    EXPECT_TRUE(ions.flags[i] & render::kParticleEscaped);
    ASSERT_GE(ions.trails[i].size(), 2u);
    const double side = ions.z[i] < 0 ? -1 : 1;
    for (size_t k = 0; k + 1 < ions.trails[i].size(); ++k)
      EXPECT_LE(side * ions.trails[i][k], side * ions.trails[i][k + 1] + 1e-9);
    EXPECT_GE(side * ions.z[i], side * ions.trails[i].back());
  }
  EXPECT_TRUE(found);
}

TEST(IonEscape, FollowedIonRecordsItsEscape) {
  Params p = escape_params();
  sph::SphSolver s(p);
  // the outermost cloud ion on the z < 0 side: the first to leave
  long id = -1;
  double z_min = 0;
  const sph::ParticleTable t = s.ion_table();
  for (size_t k = 0; k < t.z.size(); ++k)
    if (t.flag[k] == 0 && t.z[k] < z_min) z_min = t.z[k], id = t.id[k];
  ASSERT_GE(id, 0);
  IonTracker tracker;
  tracker.follow(id);
  for (int k = 0; k <= 30; ++k) {
    s.advance_to(0.005 * k);
    tracker.sample(s);
  }
  const auto& h = tracker.history();
  ASSERT_GE(h.size(), 2u);
  EXPECT_EQ(h.front().state, "cloud");
  EXPECT_DOUBLE_EQ(h.front().z, z_min);
  EXPECT_TRUE(std::isfinite(h.front().B) && std::isfinite(h.front().vd) && h.front().h > 0);
  ASSERT_EQ(h.back().state, "escaped");
  bool event = false;
  for (const auto& e : s.bared_events())
    if (e.id == id) {
      event = true;
      EXPECT_DOUBLE_EQ(h.back().t_tilde, e.t_tilde);
    }
  EXPECT_TRUE(event);
  const auto messages = tracker.take_messages();
  ASSERT_EQ(messages.size(), 2u);  // followed, then the escape
  EXPECT_NE(messages[1].find("cloud -> escaped"), std::string::npos);
}

// Strip markers of each kind at known places: colours apart, as the key says.
TEST(IonEscape, BaredAndEscapedMarkersAreApartFromPlainIons) {
  render::FrameData f;
  f.particles.x.min = -1, f.particles.x.max = 1;
  render::ParticleRow row{"ions", render::palette::ion, {-0.6, 0.0, 0.6},
                          {0, render::kParticleBared, render::kParticleEscaped}, {5, 5, 5}, {}};
  f.particles.rows = {row};
  render::Renderer r(1280, 720);
  const render::FrameGeometry g = r.geometry(f, render::Layout::Particles);
  const render::Image& im = r.render(f, render::Layout::Particles);
  const render::Color kinds[] = {render::palette::ion, render::palette::ion_bared,
                                 render::palette::ion_escaped};
  for (int k = 0; k < 3; ++k) {
    const float x = g.strip.x.to_pixel(row.z[k]);
    const render::Rect around{x - 6, g.strip.rows[0].y0, x + 6, g.strip.rows[0].y1};
    for (int other = 0; other < 3; ++other) {
      const long n = count_pixels(im, around, [&](const uint8_t* p) { return near_color(p, kinds[other], 40); });
      if (other == k) EXPECT_GT(n, 4) << "kind " << k;
      else EXPECT_EQ(n, 0) << "kind " << k << " shows colour " << other;
    }
  }
  // Colour-blind safety: the three are far apart in lightness too (bared light, escaped mid).
  auto lightness = [](render::Color c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  EXPECT_GT(std::fabs(lightness(render::palette::ion_bared) - lightness(render::palette::ion)), 60);
  EXPECT_GT(std::fabs(lightness(render::palette::ion_escaped) - lightness(render::palette::ion)), 20);
}

// The HUD with the longest values its lines take: nothing reaches the right margin, and the
// rows stand where they stood with short values.
TEST(FrameHonesty, HudTextKeepsItsMarginAndItsRows) {
  auto frame = [](bool longest) {
    render::FrameData f;
    const std::string n = longest ? "-1.23457e-300" : "1";
    f.hud = {{"t̃", longest ? "-1.234e-300   (-1.234e+300 yr)" : "0.5   (2.7e4 yr)"},
             // wide lines: their value on a row of its own, whatever its length (the same
             // in both frames, as the key column below holds these values too)
             {"B vs fd (quasi-static)", "L_1 1.23e-300  L_{1,rel} 1.23e-300  L_∞ 1.23e-300", true},
             {"Δt̃", n},
             {"limited by", "magnetosonic h/c_ms (shortened to the output time)", true},
             {"neutral\\_mass", n},
             {"flux budget", "-1.2346e-300 carried + -1.235e-300 escaped", true},
             {"flux drift (numerical)", n},
             {"dt\\_magnetosonic", n}};
    return f;
  };
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{1280, 800}, std::pair{960, 540}}) {
    render::Renderer r(w, h);
    const render::FrameGeometry g = r.geometry(frame(true), render::Layout::Full);
    const render::Image& im = r.render(frame(true), render::Layout::Full);
    const float margin = 4.0f;  // inside the panel's border
    const render::Rect right{g.hud.x1 - margin - 2, g.hud.y0 + 30, g.hud.x1 - 2, g.hud.y1 - 2};
    EXPECT_EQ(count_pixels(im, right, is_ink), 0) << w << "x" << h;
    // The key column, row by row, is the same with short values: no row moves.
    const render::Rect keys{g.hud.x0 + 2, g.hud.y0 + 30, g.hud.x0 + 60, g.hud.y1 - 2};
    std::vector<long> long_rows, short_rows;
    for (float y = keys.y0; y < keys.y1; ++y)
      long_rows.push_back(count_pixels(im, {keys.x0, y, keys.x1, y + 1}, is_ink));
    const render::Image& im2 = r.render(frame(false), render::Layout::Full);
    for (float y = keys.y0; y < keys.y1; ++y)
      short_rows.push_back(count_pixels(im2, {keys.x0, y, keys.x1, y + 1}, is_ink));
    EXPECT_EQ(long_rows, short_rows) << w << "x" << h;
  }
}

TEST(FrameHonesty, LegendCoversNoData) {
  // The sweep figure's shape: a rising line whose last point sits in the top right corner.
  render::FrameData f;
  render::Panel p;
  render::Series s{"ion\\_c\\_prime = 0", render::SeriesStyle::Line, render::palette::blue, 2, {}, {}, {}};
  for (int i = 0; i <= 20; ++i) s.x.push_back(i), s.y.push_back(std::sqrt(i));
  render::Series pts = s;
  pts.label.clear();
  pts.style = render::SeriesStyle::Points;
  p.series = {s, pts};
  p.legend = render::Corner::TopRight;
  f.panels = {p};
  render::Renderer r(1280, 720);
  const render::FrameGeometry g = r.geometry(f, render::Layout::PaperFig3);
  const render::Rect& box = g.panels[0].legend;
  ASSERT_GT(box.width(), 0);
  for (size_t i = 0; i < s.x.size(); ++i)
    EXPECT_FALSE(box.contains(g.panels[0].x.to_pixel(s.x[i]), g.panels[0].y.to_pixel(s.y[i]))) << i;
}

TEST(FrameHonesty, TheUnstableStretchHasABandOfItsOwn) {
  Profile now;
  now.t_tilde = 1;
  for (int i = 0; i <= 100; ++i) now.z.push_back(0.1 * i);
  std::vector<double> T(now.z.size(), 10.0), unstable(now.z.size(), 0.0);
  for (int i = 40; i <= 60; ++i) unstable[i] = 1;
  now.extra = {{"T_K", T}, {"unstable", unstable}};
  const PlotUnits units{false, Params().tilde_units()};
  const auto p = temperature_panel(now, "sph gas", units, {});
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(p->shaded.empty());  // grey is "out of cloud" only
  ASSERT_EQ(p->marked.size(), 1u);
  EXPECT_EQ(p->marked_label, "isobarically unstable");
  render::FrameData f;
  render::Panel cloud = *p;
  cloud.shaded = {{8.5, 10}};
  cloud.shaded_label = "out of cloud";
  f.panels = {cloud};
  render::Renderer r(1280, 720);
  const render::FrameGeometry g = r.geometry(f, render::Layout::PaperFig3);
  const render::Image& im = r.render(f, render::Layout::PaperFig3);
  const auto& pg = g.panels[0];
  const int y = int(pg.plot.y1) - 3;
  const uint8_t* mark = im.pixel(int(pg.x.to_pixel(5.0)), y);
  const uint8_t* grey = im.pixel(int(pg.x.to_pixel(9.2)), y);
  EXPECT_TRUE(near_color(mark, {252, 222, 160, 255}, 12));
  EXPECT_TRUE(near_color(grey, {205, 205, 205, 255}, 12));
  // Both kinds are in the legend.
  EXPECT_GT(count_pixels(im, pg.legend, [](const uint8_t* q) { return near_color(q, {252, 222, 160, 255}, 12); }), 20);
}

TEST(FrameHonesty, FluxBudgetSplitsCarriedAndEscapedWithAZeroDriftWhenNothingIsLost) {
  Params params;
  Diagnostics first, now;
  first.values = {{"flux", 4.0}, {"flux_carried", 4.0}, {"flux_escaped", 0.0}};
  now.values = {{"flux", 3.5}, {"flux_carried", 3.5}, {"flux_escaped", 0.5}};
  const auto lines = hud_lines(1.0, now, first, params, params.tilde_units());
  auto value_of = [&](const std::string& key) {
    for (const auto& l : lines)
      if (l.key == key) return l.value;
    return std::string("(missing)");
  };
  EXPECT_EQ(value_of("flux budget"), "3.5 carried + 0.5 escaped");
  EXPECT_EQ(value_of("flux drift (numerical)"), "0");
  EXPECT_EQ(value_of("flux drift"), "(missing)");  // no drift that counts the escaped flux
  EXPECT_EQ(value_of("flux\\_escaped"), "(missing)");
}

TEST(FrameHonesty, PlainNamesKeepTheirUnderscoreAndMarkupIsFormatted) {
  render::Renderer keep_context(64, 64);  // an ImGui context with the fonts
  ImGuiIO& io = ImGui::GetIO();
  const render::TextStyle style{io.Fonts->Fonts[1], io.Fonts->Fonts[3]};
  const render::TextStyle plain{io.Fonts->Fonts[1], io.Fonts->Fonts[3], false};
  EXPECT_EQ(render::escape_markup("B_c"), "B\\_c");
  EXPECT_FLOAT_EQ(render::measure_text(style, render::escape_markup("B_c")).x,
                  render::measure_text(plain, "B_c").x);
  // "L_{1,rel}" is drawn as L with a subscript: narrower than its raw characters.
  EXPECT_LT(render::measure_text(style, "L_{1,rel}").x, render::measure_text(plain, "L_{1,rel}").x);
}

TEST(FrameHonesty, OnePaletteIonsNeutralsAndGreyReferences) {
  const EscapeRun& r = run();
  const render::FrameData& f = r.frames.back();
  EXPECT_EQ(f.particles.rows[0].label, "ions");
  auto same = [](render::Color a, render::Color b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
  EXPECT_TRUE(same(f.particles.rows[0].color, render::palette::ion));
  EXPECT_TRUE(same(f.particles.rows[1].color, render::palette::neutral));
  EXPECT_EQ(f.panels[0].series[0].label, "sph ions");
  EXPECT_TRUE(same(f.panels[0].series[0].color, render::palette::ion));
  EXPECT_EQ(f.panels[1].series[0].label, "sph neutrals");  // the density panel's points
  EXPECT_TRUE(same(f.panels[1].series[0].color, render::palette::neutral));
  for (size_t i = 0; i < 3; ++i) {
    const auto c = render::palette::reference_shade(i);
    EXPECT_TRUE(c.r == c.g && c.g == c.b) << "reference line " << i << " is a grey";
  }
}

}  // namespace
}  // namespace adl::app
