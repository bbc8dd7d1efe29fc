// app/pictures/: solver output -> FrameData (units, panels, the paper's figures, the
// heads-up lines) and the picture outputs, checked against the physics notes' numbers
// and through real rendering.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/pictures/paper_figures.hpp"
#include "app/pictures/picture_output.hpp"
#include "app/pictures/profile_frames.hpp"
#include "app/pictures/sph_frame.hpp"
#include "render/frame.hpp"
#include "solver/fd/fd_solver.hpp"
#include "solver/physics/layer.hpp"
#include "tests/render/pixels.hpp"

namespace adl::app {
namespace {
namespace fs = std::filesystem;

TEST(RenderFrames, PhysicalUnitsFollowTheTildeUnits) {
  const Params params;  // the paper's case
  const PlotUnits physical{true, params.tilde_units()}, tilde{false, params.tilde_units()};
  // physics.md: length unit 531.1 AU, B unit 87.70 nT, v_d unit 23.40 m/s.
  EXPECT_NEAR(physical.z(1.0), 531.1, 0.1);
  EXPECT_NEAR(physical.B(1.0), 87.70, 0.01);
  EXPECT_NEAR(physical.vd(1.0), 0.02340, 1e-5);
  EXPECT_NEAR(physical.rho(0.5), 1.7e-14, 1e-17);
  EXPECT_EQ(tilde.z(2.5), 2.5);
  EXPECT_EQ(physical.B_title(), "B (nT)");
  EXPECT_EQ(tilde.rho_title(), "ρ̃");
  EXPECT_EQ(tilde.vd_title(), "ṽ_d");
}

TEST(RenderFrames, Fig1HoldsTheInitialLayerOfThePaper) {
  const render::FrameData f = paper_fig1(Params{});
  ASSERT_EQ(f.panels.size(), 3u);
  const render::Series& neutral = f.panels[0].series.at(0);
  const render::Series& ion = f.panels[1].series.at(0);
  const render::Series& drift = f.panels[2].series.at(0);
  const size_t mid = neutral.x.size() / 2;
  EXPECT_NEAR(neutral.x[mid], 0.0, 1e-9);
  EXPECT_NEAR(neutral.y[mid], 1.7e-14, 1e-18);  // rho0
  EXPECT_NEAR(ion.y[mid] / 9.78e-22, 1.0, 0.01);  // physics.md: ion density at the centre
  EXPECT_NEAR(drift.y[mid], 0.0, 1e-12);
  EXPECT_NEAR(drift.y.front(), -drift.y.back(), 1e-12);  // outward on both sides
  EXPECT_GT(drift.y[mid + 100], 0.0);  // outward: positive above the mid-plane
  // Out-of-cloud medium beyond 4.5 z_inf = 4.5 x 1062.2 AU, on both sides.
  const auto& bands = f.panels[0].shaded;
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_NEAR(bands[1].from, 4.5 * 1062.2, 1.0);
  EXPECT_NEAR(bands[0].to, -4.5 * 1062.2, 1.0);
  EXPECT_TRUE(f.panels[0].y.log);
  EXPECT_TRUE(f.panels[1].y.log);
  EXPECT_FALSE(f.panels[2].y.log);
}

std::vector<Profile> fd_profiles(const std::vector<double>& times) {
  Params p;
  p.set("fd_points", 300.0);
  FdSolver solver(FdConfig::from(p));
  std::vector<Profile> out;
  for (double t : times) {
    solver.advance_to(t);
    out.push_back(solver.profile());
  }
  return out;
}

TEST(RenderFrames, Fig2HasOneCurveATimeInBothPanels) {
  const auto profiles = fd_profiles({0, 3, 5});
  const render::FrameData f = paper_fig2(profiles);
  ASSERT_EQ(f.panels.size(), 2u);
  ASSERT_EQ(f.panels[0].series.size(), 3u);
  EXPECT_EQ(f.panels[0].series[1].label, "t̃ = 3");
  EXPECT_EQ(f.panels[1].series[2].y, profiles[2].rho);
  EXPECT_EQ(f.panels[0].series[2].y, profiles[2].vd);
}

TEST(RenderFrames, ProfilePanelsShowBRhoAndDriftWithTheSpitzerLine) {
  const auto profiles = fd_profiles({0});
  const Params params;
  const PlotUnits units{false, params.tilde_units()};
  const auto panels = profile_panels({{"fd", &profiles[0], render::palette::blue}}, units, 1.0);
  ASSERT_EQ(panels.size(), 3u);
  EXPECT_EQ(panels[0].y.title, "B̃");
  EXPECT_TRUE(panels[1].y.log);
  EXPECT_EQ(panels[1].series.back().label, "Spitzer sheet");
  EXPECT_EQ(panels[2].series.at(0).y, profiles[0].vd);
  // The initial state (rho~ = sech^2(z/2)/2) is far from the Spitzer sheet: L1 > 0.
  ASSERT_EQ(panels[1].notes.size(), 3u);
  EXPECT_EQ(panels[1].notes[1].rfind("L_1 = ", 0), 0u);
  EXPECT_NE(panels[1].notes[1], "L_1 = 0");
  // Shaded beyond the cloud edge, 4.5 z_inf = 9 z~.
  EXPECT_NEAR(panels[0].shaded.at(0).from, 9.0, 1e-12);
}

TEST(RenderFrames, ProfileCurveIsDrawnAtItsValue) {
  // End to end: B~ of the initial layer at z~ = 2 lands on the pixel the geometry gives.
  const auto profiles = fd_profiles({0});
  const Params params;
  const PlotUnits units{false, params.tilde_units()};
  render::FrameData f;
  f.panels = profile_panels({{"fd", &profiles[0], render::palette::blue}}, units, 1.0);
  render::Renderer r(1280, 720);
  const render::FrameGeometry g = r.geometry(f, render::Layout::Profiles);
  const render::Image& im = r.render(f, render::Layout::Profiles);
  const double z = 2.0, B = layer::initial_B(z, 1.0);
  const int x = int(g.panels[0].x.to_pixel(z)), y = int(g.panels[0].y.to_pixel(B));
  bool found = false;
  for (int dy = -2; dy <= 2 && !found; ++dy)
    found = render::testing::near_color(im.pixel(x, y + dy), render::palette::blue);
  EXPECT_TRUE(found);
}

TEST(RenderFrames, HudLinesCarryTimeDriftAndChangedParameters) {
  Params params;
  params.set("alpha0", 2.0);
  Diagnostics first, now;
  first.values = {{"flux", 2.0}};
  now.values = {{"flux", 2.0 * (1 + 1e-9)}};
  now.steps = 42;
  now.dt = 0.01;
  now.limiter = "fd_dt_max";
  const auto lines = hud_lines(1.0, now, first, params, params.tilde_units());
  auto value_of = [&](const std::string& key) {
    for (const auto& l : lines)
      if (l.key == key) return l.value;
    return std::string("(missing)");
  };
  EXPECT_NE(value_of("t̃").find(" yr)"), std::string::npos);
  EXPECT_EQ(value_of("steps"), "42");
  EXPECT_EQ(value_of("Δt̃"), "0.01");
  EXPECT_EQ(value_of("limited by"), "fd\\_dt\\_max");  // a name: drawn as written
  EXPECT_EQ(value_of("flux drift"), "1e-09");
  EXPECT_EQ(value_of("set alpha0"), "2");
}

TEST(RenderFrames, PictureOutputWritesFramesAndTheLastPng) {
  const fs::path d = fs::temp_directory_path() / ("adl_render_frames_" + std::to_string(getpid()));
  fs::remove_all(d);
  RenderOptions options;
  options.width = 200, options.height = 120;
  options.frames_dir = (d / "frames").string();
  options.png_path = (d / "last.png").string();
  {
    PictureOutput out(options, "test", 0.0, 1.0);
    ASSERT_TRUE(out.wanted());
    render::FrameData f;
    f.title = "one";
    out.add(f, 0.0);
    f.title = "two";
    out.add(f, 1.0);  // at the end: the last PNG
    out.finish([&] { return f; });
  }
  EXPECT_TRUE(fs::is_regular_file(d / "frames" / "test_00000.png"));
  EXPECT_TRUE(fs::is_regular_file(d / "frames" / "test_00001.png"));
  EXPECT_EQ(fs::file_size(d / "last.png"), fs::file_size(d / "frames" / "test_00001.png"));
  EXPECT_FALSE(PictureOutput(RenderOptions{}, "test").wanted());
  fs::remove_all(d);
}

}  // namespace
}  // namespace adl::app
