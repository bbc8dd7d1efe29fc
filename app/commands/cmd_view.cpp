// adlayer view [SCENE.lua]: the scene live in a window (docs/window.md; the window itself
// is window/: the SDL loop in view.cpp, the control panel in controls_panel.cpp). Here the
// command: its options, checked before a window opens, and the start.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"

#include "render/frame.hpp"
#include "solver/core/params.hpp"
#include "window/view.hpp"

namespace {
using namespace adl;
using namespace adl::app;

using window::ViewOptions;

void add_view_options(CLI::App& app, ViewOptions& o, std::string& size, std::string& units) {
  app.add_option("scene", o.scene, "a Lua scene to run in the window: a path, or a name in scenes/ "
                 "(e.g. teaching)")->type_name("SCENE.lua");
  add_set_option(app, o.sets);
  app.add_option("--out", o.out_dir, "folder for the scene's files")->type_name("DIR")
      ->capture_default_str();
  app.add_option("--size", size, "window size in pixels, WxH (default 1280x720, fits a 1280x800 "
                 "projector; shrunk to the screen; resizable)")->type_name("WxH");
  std::string layouts;
  for (const auto& l : render::layout_names()) layouts += (layouts.empty() ? "" : ", ") + l;
  app.add_option("--layout", o.layout, "frame layout; allowed: " + layouts)
      ->check(app::one_of(render::layout_names()))->capture_default_str();
  app.add_option("--units", units, "units of the axes, heads-up, times and log: tilde or physical "
                 "(AU, kg/m^3, nT, km/s, yr)")
      ->check(app::one_of({"tilde", "physical"}))->capture_default_str();
  app.add_flag("--paused", o.start_paused, "start paused");
  app.add_flag("--large-text", o.large_text, "text 1.3 times larger, for projectors (key t)");
  app.add_flag("--offscreen", o.offscreen, "run without showing a window (no display needed; tests)");
  app.add_option("--history-mb", o.history_mib, "memory for the time slider's earlier frames, MiB")
      ->type_name("MIB")->check(number_in(1, 65536))->capture_default_str();
  const CLI::Validator real = number_in(-1e300, 1e300);
  app.add_option("--speed", o.speed, "simulated t~ per second of wall time (> 0)")
      ->type_name("T_PER_S")->check(real)->capture_default_str();
  app.add_option("--step", o.step, "t~ of one step; the window shows a new state every step (> 0)")
      ->type_name("T")->check(real)->capture_default_str();
  app.add_option("--hold-at", o.hold_at, "pause when t~ reaches T (tests, demonstrations)")
      ->type_name("T")->check(real);
  app.add_option("--dump-frame", o.dump_frame, "at the hold: write the window's pixels")
      ->type_name("FILE.png");
  app.add_option("--dump-headless", o.dump_headless, "at the hold: the same state rendered "
                 "headlessly")->type_name("FILE.png");
  app.add_flag("--print-controls", o.print_controls, "print the controls panel's widgets and the "
               "window's layout (tests)");
}

// After parsing: the checks that need all options, before a window opens.
ViewOptions resolve(ViewOptions o, const std::string& size, const std::string& units) {
  if (!size.empty()) parse_size(size, o.width, o.height);
  o.physical = units == "physical";
  if (!(o.speed > 0) || !(o.step > 0)) throw UsageError("--speed and --step must be positive");
  Params checked;  // --set is refused here, before a window opens
  for (const auto& nv : o.sets) {
    if (nv.find('=') == std::string::npos || nv[0] == '=')
      throw UsageError("--set: expected NAME=VALUE, got '" + nv + "'");
    try {
      checked.assign(nv);
    } catch (const ParamError& e) {
      throw UsageError(std::string("--set: ") + e.what());
    }
  }
  if (!o.scene.empty()) o.scene = find_scene(o.scene);  // a path, or a name in scenes/
  render::parse_layout(o.layout);  // throws the list of layouts
  return o;
}

int run_view(const ViewOptions& o) {
  prepare_out_dir(o.out_dir);
  try {
    return window::show(o);
  } catch (const UsageError&) {
    throw;
  } catch (const window::NoDisplay& e) {
    std::fprintf(stderr,
                 "adlayer view: %s.\n  The window needs a display: run it on a desktop, over ssh -X, or "
                 "under a virtual one (xvfb-run adlayer view ...);\n  --offscreen runs it without a "
                 "window; headless frames: adlayer run SCENE (frame(), movie_start()).\n",
                 e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adlayer view: %s\n", e.what());
    return 1;
  }
}
Runner define_view(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  auto size = std::make_shared<std::string>(), units = std::make_shared<std::string>("tilde");
  add_view_options(app, *o, *size, *units);
  return [o, size, units](const std::string&) { return run_view(resolve(*o, *size, *units)); };
}
}  // namespace

ADL_COMMAND("view",
            "[SCENE.lua] [--set NAME=VALUE]... [--out DIR] [--size WxH] [--layout NAME] "
            "[--units tilde|physical] [--paused] [--large-text] [--offscreen] [--history-mb MIB] "
            "[--speed T_PER_S] [--step T] [--hold-at T] [--dump-frame FILE.png] "
            "[--dump-headless FILE.png] [--print-controls]",
            "the scene live in a window (SDL2): play, pause, step, time slider, parameter sliders, PNG, movie",
            "  adlayer view teaching --speed 0.05 --paused --out out/lecture\n"
            "  adlayer view scenes/fig3.lua --layout particles --speed 0.5 --paused\n",
            define_view);
