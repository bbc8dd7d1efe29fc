// The window of `adlayer view` on a 1280x800 projector (Xvfb), as a lecture needs it: it fits
// by default and scales with its size (the frame drawn afresh at its place on screen, its
// aspect kept, letterboxed: read back from a screenshot), shows physical units in the
// heads-up lines, puts a stop in a banner over the frame, refuses to start without a display
// (and runs with --offscreen), and its time slider shows an earlier frame.
#include <cmath>

#include "solver/core/params.hpp"
#include "tests/app/test_view_harness.hpp"
#include "tests/run_binary.hpp"

namespace {
using namespace adl::view_testing;

constexpr int kBarGrey[3] = {40, 40, 44};  // the letterbox (window/screen.cpp)

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};
struct Layout {
  int window_w = 0, window_h = 0;
  Rect frame, panel;
  double text = 0;
};
// The last "layout ..." line of --print-controls (window pixels).
Layout parse_layout(const std::smatch& m) {
  Layout l;
  l.window_w = std::stoi(m[1]), l.window_h = std::stoi(m[2]);
  l.frame = {std::stoi(m[3]), std::stoi(m[4]), std::stoi(m[5]), std::stoi(m[6])};
  l.panel = {std::stoi(m[7]), std::stoi(m[8]), std::stoi(m[9]), std::stoi(m[10])};
  l.text = std::stod(m[11]);
  return l;
}
std::string layout_pattern(const std::string& window) {
  return "layout window " + window + " frame (\\d+) (\\d+) (\\d+) (\\d+) panel (\\d+) (\\d+) (\\d+) (\\d+) text ([0-9.]+)\n";
}

// The last layout line of the window size in `out`.
Layout last_layout(const fs::path& out, const std::string& window) {
  const std::string all = read_file(out);
  const std::regex re(layout_pattern(window));
  Layout l;
  for (auto it = std::sregex_iterator(all.begin(), all.end(), re); it != std::sregex_iterator(); ++it)
    l = parse_layout(*it);
  return l;
}

bool same_pixel(const uint8_t* a, const int b[3]) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

TEST_F(ViewTest, FitsAProjectorAndScalesTheFrameWithTheWindow) {
  const fs::path out = dir_ / "out.txt";
  const fs::path headless = dir_ / "headless.png";
  Process view(view_command("--paused --hold-at 0.04 --print-controls --dump-headless '" + headless.string() + "'"),
               out, display_);
  std::string text;
  ASSERT_FALSE(wait_for(out, layout_pattern("(\\d+) (\\d+)"), text).empty()) << text;
  const WindowGeometry g0 = window_geometry();
  EXPECT_LE(g0.width, 1280);  // the default fits the projector
  EXPECT_LE(g0.height, 800);
  EXPECT_GE(g0.width, 1000);  // and uses it
  // Resized: the frame drawn afresh at its new place, 16:9, beside the panel.
  xdotool("windowsize " + window_id() + " 1000 620");
  const std::smatch m = wait_for(out, layout_pattern("(1000) (620)"), text);
  ASSERT_FALSE(m.empty()) << text;
  const Layout l = parse_layout(m);
  EXPECT_NEAR(double(l.frame.w) / l.frame.h, 16.0 / 9, 2.0 / l.frame.h);  // the aspect kept
  EXPECT_EQ(l.frame.w + l.panel.w, 1000);                                   // the width used
  EXPECT_EQ(l.frame.y, (620 - l.frame.h) / 2);                              // letterboxed, centred
  EXPECT_GT(l.frame.y, 10);
  // One step to the hold: the same state drawn by a fresh headless renderer at the frame's
  // size, against the screen, pixel by pixel (no banner while held).
  key("period");  // paused at the first step, t~ = 0.02
  ASSERT_FALSE(wait_for(out, "held at t~ = 0.04\n", text).empty()) << text;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  xdotool("mousemove 1270 790");  // the pointer off the frame
  const Pixels frame = decode_picture(headless, dir_ / "frame.ppm");
  const Pixels screen = screenshot("screen");
  const WindowGeometry g = window_geometry();
  ASSERT_EQ(frame.width, l.frame.w);  // drawn at its size on screen: scaled, not cropped
  ASSERT_EQ(frame.height, l.frame.h);
  ASSERT_GE(screen.width, g.x + 1000);
  ASSERT_GE(screen.height, g.y + 620);
  size_t differing = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const uint8_t* a = frame.at(x, y);
      const uint8_t* b = screen.at(g.x + l.frame.x + x, g.y + l.frame.y + y);
      differing += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
    }
  EXPECT_EQ(differing, 0u) << "the frame on screen differs from the frame drawn at its size";
  // The bars above and below the frame: the letterbox grey, nothing of the frame.
  size_t bar_pixels = 0, grey = 0;
  for (int y : {2, l.frame.y - 2, l.frame.y + l.frame.h + 1, 617})
    for (int x = 0; x < l.frame.w; x += 7, ++bar_pixels) grey += same_pixel(screen.at(g.x + x, g.y + y), kBarGrey);
  EXPECT_EQ(grey, bar_pixels);
  close_window();
  ASSERT_EQ(view.wait(15), 0) << read_file(out);
}

TEST_F(ViewTest, TextStaysReadableAndLargeTextGrowsIt) {
  const fs::path out = dir_ / "out.txt";
  Process view(view_command("--hold-at 0.1 --print-controls --size 640x400"), out, display_);
  std::string text;
  std::smatch m = wait_for(out, layout_pattern("(640) (400)"), text);
  ASSERT_FALSE(m.empty()) << text;
  const Layout small = parse_layout(m);
  // Fonts follow rows / 720 times the text scale: labels (15 px at 720 rows) never under 12 px.
  EXPECT_GE(15.0 * small.frame.h / 720 * small.text, 12.0 - 1e-3);
  ASSERT_FALSE(wait_for(out, "held at t~ = 0.1\n", text).empty()) << text;
  xdotool("windowsize " + window_id() + " 1280 720");
  m = wait_for(out, layout_pattern("(1280) (720)"), text);
  ASSERT_FALSE(m.empty()) << text;
  const Layout normal_layout = parse_layout(m);
  const double normal = normal_layout.text;
  key("t");  // large text: the renderers made again, with a larger text scale
  double large = normal;
  for (int i = 0; i < 200 && large == normal; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    large = last_layout(out, "(1280) (720)").text;
  }
  EXPECT_NEAR(normal, std::max(1.0, 0.8 * 720 / normal_layout.frame.h), 1e-4);  // the frame's own size, or readable
  EXPECT_NEAR(large, 1.3, 1e-4);  // window/window_fit.cpp kLargeText
  close_window();
  ASSERT_EQ(view.wait(15), 0) << read_file(out);
}

TEST_F(ViewTest, PhysicalUnitsInTheHeadsUpAxesAndLog) {
  const fs::path out = dir_ / "out.txt";
  const fs::path plain_out = dir_ / "plain.txt";
  std::string text, plain;
  {
    Process view(view_command("--hold-at 0.5"), plain_out, display_);
    ASSERT_FALSE(wait_for(plain_out, "held at t~ = 0.5\n", plain).empty()) << plain;
    close_window();
    ASSERT_EQ(view.wait(15), 0);
  }
  Process view(view_command("--hold-at 0.5 --units physical"), out, display_);
  ASSERT_FALSE(wait_for(out, "held at t~ = 0.5\n", text).empty()) << text;
  close_window();
  ASSERT_EQ(view.wait(15), 0);
  const adl::TildeUnits u = adl::Params().tilde_units();  // fig2.lua: the paper's parameters
  std::smatch m;
  // The time in years, as t~ times the unit of time (4 digits shown).
  ASSERT_TRUE(std::regex_search(text, m, std::regex("view: hud t = ([0-9.e+-]+) yr +\\(t̃ = 0.5\\)")));
  EXPECT_NEAR(std::stod(m[1]), 0.5 * u.time / adl::si::yr, 1e-3 * 0.5 * u.time / adl::si::yr);
  // The central field in nT: the tilde value times B's unit.
  std::smatch t;
  ASSERT_TRUE(std::regex_search(plain, t, std::regex("view: hud B\\\\?_c = ([0-9.e+-]+)\n")));
  ASSERT_TRUE(std::regex_search(text, m, std::regex("view: hud B\\\\?_c = ([0-9.e+-]+) nT\n")));
  EXPECT_NEAR(std::stod(m[1]), std::stod(t[1]) * u.B * 1e9, 1e-5 * std::stod(m[1]));
  ASSERT_TRUE(std::regex_search(text, m, std::regex("view: hud rho\\\\?_c = ([0-9.e+-]+) kg/m\\^3\n")));
  EXPECT_NE(text.find("view: axes z (AU) | B (nT)"), std::string::npos) << text;
  EXPECT_NE(text.find("log: t = 0 yr: solver fd started"), std::string::npos) << text;
  EXPECT_EQ(text.find("view: hud t̃ ="), std::string::npos) << text;
}

TEST_F(ViewTest, StopIsShownInABannerOverTheFrame) {
  const fs::path scene = dir_ / "collapse.lua";
  std::ofstream(scene) << "set('sph_particles', 100)\nset('sph_min_dt_ratio', 0.9)\nsolver('sph')\n";
  const fs::path out = dir_ / "out.txt";
  Process view(view_command("--print-controls", scene.string()), out, display_);
  std::string text;
  std::smatch m = wait_for(out, layout_pattern("(\\d+) (\\d+)"), text);
  ASSERT_FALSE(m.empty()) << text;
  const Layout l = parse_layout(m);
  ASSERT_FALSE(wait_for(out, "view: the run stopped at t~ = [^\n]*sph_min_dt_ratio = 0.9", text, 60).empty()) << text;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const WindowGeometry g = window_geometry();
  Pixels screen = screenshot("banner");
  ASSERT_GT(screen.width, 0);
  // The banner: vermillion across the frame's top, where the frame's title would be.
  const auto banner_at = [&](const Pixels& s, int x) {
    const uint8_t* p = s.at(g.x + l.frame.x + x, g.y + l.frame.y + 2);
    return p[0] > 150 && p[1] < 90 && p[2] < 40;
  };
  int red = 0;
  for (int x = 1; x < l.frame.w; x += 10) red += banner_at(screen, x);
  EXPECT_GT(red, 0.9 * (l.frame.w / 10)) << "no banner over the frame";
  key("Return");  // dismissed
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  screen = screenshot("dismissed");
  red = 0;
  for (int x = 1; x < l.frame.w; x += 10) red += banner_at(screen, x);
  EXPECT_EQ(red, 0);
  close_window();
  ASSERT_EQ(view.wait(15), 0) << read_file(out);
}

TEST_F(ViewTest, TimeSliderShowsAnEarlierFrame) {
  // The frame at t~ = 0.5, as a run held there shows it.
  const fs::path held_out = dir_ / "held.txt";
  std::string text;
  {
    Process view(view_command("--hold-at 0.5 --dump-frame '" + (dir_ / "held.png").string() + "'"),
                 held_out, display_);
    ASSERT_FALSE(wait_for(held_out, "held at t~ = 0.5\n", text).empty()) << text;
    close_window();
    ASSERT_EQ(view.wait(15), 0);
  }
  const fs::path out = dir_ / "out.txt";
  const fs::path& shots = dir_;
  Process view(view_command("--hold-at 1 --print-controls"), out, display_);
  ASSERT_FALSE(wait_for(out, "held at t~ = 1\n", text).empty()) << text;
  // 25 frames back (one kept every 0.02 t~), then the frame shown written.
  key("--repeat 25 Left");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  key("p");
  ASSERT_FALSE(wait_for(out, "frame written to [^\n]*view_t0\\.5\\.png\n", text).empty()) << text;
  EXPECT_TRUE(read_file(shots / "view_t0.5.png") == read_file(dir_ / "held.png"))
      << "the slider's frame at t~ = 0.5 is not the frame shown at t~ = 0.5";
  // The slider clicked at its start: the first frame kept (the first step's); End: live again.
  const std::smatch c = wait_for(out, "control history (\\d+) (\\d+) (\\d+) (\\d+)\n", text);
  ASSERT_FALSE(c.empty()) << text;
  const int y = (std::stoi(c[2]) + std::stoi(c[4])) / 2;
  const std::string move = "mousemove --window " + window_id() + " ";
  xdotool(move + std::to_string(std::stoi(c[1]) + 1) + " " + std::to_string(y) +
          " sleep 0.1 mousedown 1 sleep 0.2 mouseup 1");
  key("p");
  ASSERT_FALSE(wait_for(out, "frame written to [^\n]*view_t0\\.02\\.png\n", text).empty()) << text;
  key("End p");
  ASSERT_FALSE(wait_for(out, "frame written to [^\n]*view_t1\\.png\n", text).empty()) << text;
  EXPECT_FALSE(read_file(shots / "view_t0.02.png") == read_file(shots / "view_t1.png"));
  close_window();
  ASSERT_EQ(view.wait(15), 0) << read_file(out);
}

// No display: a clear refusal, exit status 1; --offscreen runs without one.
TEST_F(ViewTest, RefusesToStartWithoutADisplayUnlessOffscreen) {
  const fs::path out = dir_ / "out.txt";
  {
    Process view(view_command(""), out, "");
    ASSERT_EQ(view.wait(20), 1) << read_file(out);
  }
  const std::string refusal = read_file(out);
  EXPECT_NE(refusal.find("adlayer view: no display to open a window on"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("--offscreen"), std::string::npos) << refusal;
  const fs::path off = dir_ / "offscreen.txt";
  Process view(view_command("--offscreen --hold-at 0.2 --dump-frame '" + (dir_ / "off.png").string() + "'"),
               off, "");
  std::string text;
  ASSERT_FALSE(wait_for(off, "held at t~ = 0.2\n", text).empty()) << text;
  EXPECT_GT(fs::file_size(dir_ / "off.png"), 10000u);
  view.terminate();  // as Ctrl-C on the terminal: the window closes cleanly
  ASSERT_EQ(view.wait(15), 0) << read_file(off);
  EXPECT_NE(read_file(off).find("view: closed after"), std::string::npos);
}

}  // namespace
