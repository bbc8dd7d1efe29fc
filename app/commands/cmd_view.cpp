// adlayer view [SCENE.lua]: the scene live in a window (docs/window.md; the window itself
// is window/: the SDL loop in view.cpp, the control panel in controls_panel.cpp). Here the
// command: its options, checked before a window opens, and the start.
#include <cmath>
#include <cstdio>
#include <filesystem>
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

ViewOptions parse_view_options(const std::vector<std::string>& args) {
  ViewOptions o;
  auto number = [](const std::string& opt, const std::string& text) {
    try {
      size_t used = 0;
      const double v = std::stod(text, &used);
      if (used == text.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    throw UsageError(opt + " needs a number, got '" + text + "'");
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return option_value(args, i); };
    if (a == "--set") o.sets.push_back(value());
    else if (a == "--out") o.out_dir = value();
    else if (a == "--size") parse_size(value(), o.width, o.height);
    else if (a == "--layout") o.layout = value();
    else if (a == "--units") {
      const std::string u = value();
      if (u != "tilde" && u != "physical") throw UsageError("--units: tilde or physical, got '" + u + "'");
      o.physical = u == "physical";
    } else if (a == "--paused") o.start_paused = true;
    else if (a == "--speed") o.speed = number(a, value());
    else if (a == "--step") o.step = number(a, value());
    else if (a == "--hold-at") o.hold_at = number(a, value());
    else if (a == "--dump-frame") o.dump_frame = value();
    else if (a == "--dump-headless") o.dump_headless = value();
    else if (a == "--print-controls") o.print_controls = true;
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
    else if (o.scene.empty()) o.scene = a;
    else throw UsageError("only one scene file may be given");
  }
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
  if (!o.scene.empty() && !std::filesystem::exists(o.scene))
    throw UsageError("scene file '" + o.scene + "' does not exist (scenes are in scenes/)");
  render::parse_layout(o.layout);  // throws the list of layouts
  return o;
}

int run_view(const std::vector<std::string>& args, const std::string&) {
  const ViewOptions o = parse_view_options(args);
  prepare_out_dir(o.out_dir);
  try {
    return window::show(o);
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adlayer view: %s\n", e.what());
    return 1;
  }
}
}  // namespace

ADL_COMMAND("view",
            "[SCENE.lua] [--set NAME=VALUE]... [--out DIR] [--size WxH] [--layout NAME] "
            "[--units tilde|physical] [--paused] [--speed T_PER_S] [--step T] [--hold-at T] "
            "[--dump-frame FILE.png] [--dump-headless FILE.png] [--print-controls]",
            "the scene live in a window (SDL2): play, pause, step, parameter sliders, PNG, movie",
            run_view);
