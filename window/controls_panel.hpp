#pragma once
// The control panel beside the frame (Dear ImGui widgets, drawn inside the ImGui frame of
// the panel's own Renderer): play, pause, step, restart, speed, PNG, snapshot, movie, the
// solvers and references, and a slider (checkbox, list) per parameter over the table's
// range. It changes nothing itself: each widget calls the view back as it is used.
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/session/run.hpp"
#include "solver/core/params.hpp"
#include "window/frame_history.hpp"

namespace adl::window {

// What the panel shows.
struct PanelState {
  const app::Run& run;  // read as the panel draws (a parameter set above shows below)
  double frames_per_second;
  bool playing, held, recording, in_scene;
  double speed;  // t~ per second of wall time
  bool physical, large_text, message_shown;
  const FrameHistory& history;
  long replay;  // the history frame shown, -1: live
};

// A Lua literal of a slider's value for set(), as the console would type it.
std::string lua_literal(const ParamSpec& spec, double value);

// A time as the window shows it: "t~ = 0.3" or, in physical units, "t = 1.6e+04 yr".
std::string shown_time(double t_tilde, const TildeUnits& clock, bool physical);

// What the widgets do, called during draw() in the order of the widgets.
struct PanelActions {
  std::function<void()> toggle_play, step, restart, png, snapshot, toggle_movie;
  std::function<void(double)> set_speed;
  std::function<void(const std::string&)> queue_line;  // a console line for the view's loop
  std::function<void(const ParamSpec&, double)> set_parameter;
  std::function<void(size_t)> replay;  // show the history's frame i (pauses)
  std::function<void()> live, toggle_units, toggle_large_text, dismiss;
};

class ControlsPanel {
 public:
  // width x height: the panel's pixels; x_offset: its left edge in the window, for
  // print_controls (each widget's window rectangle printed once, for tests).
  ControlsPanel(int width, int height, int x_offset, bool print_controls, PanelActions actions);
  // After a resize: the panel's pixels and its left edge in the window.
  void place(int width, int height, int x_offset);
  void draw(const PanelState& state);

 private:
  void report_control(const std::string& name);
  void time_controls(const PanelState& state);
  void history_controls(const PanelState& state);
  std::vector<std::string> shown_groups(const app::Run& run) const;
  void parameter_control(const ParamSpec& spec, double current);

  int width_, height_, x_offset_;
  bool print_controls_;
  PanelActions actions_;
  std::map<std::string, double> editing_;  // sliders being dragged
  std::set<std::string> reported_;
};

}  // namespace adl::window
