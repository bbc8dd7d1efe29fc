#pragma once
// The live window of `adlayer view` (docs/window.md): the scene's frame, drawn by the
// headless renderer (same OSMesa + Dear ImGui path, same pixels) and shown through SDL2's
// software renderer, beside a control panel (controls_panel.hpp) that takes the mouse.
// Slider changes and the lines typed on standard input go through the same Lua set() path
// as the console, so they are logged with their time.
#include <stdexcept>
#include <string>
#include <vector>

namespace adl::window {

// No display to open a window on (and no --offscreen): the view refuses to start.
struct NoDisplay : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ViewOptions {
  std::string scene, out_dir = ".";
  std::vector<std::string> sets;  // NAME=VALUE, already validated
  int width = 1280, height = 720;  // the window (fits a 1280x800 projector); shrunk to the screen
  std::string layout = "full";
  bool physical = false;
  bool start_paused = false;
  double speed = 1.0;        // t~ per second of wall time
  double step = 0.02;        // t~ of one step: the window can show a new state every step
  double hold_at = -1;       // pause when t~ reaches this (tests, demonstrations)
  std::string dump_frame;    // at the hold: the window's frame pixels, read back from SDL
  std::string dump_headless; // at the hold: the same state rendered headlessly
  bool print_controls = false;  // also the layout after each resize
  bool large_text = false;      // projectors: text 1.3 times larger (key t)
  bool offscreen = false;       // SDL's offscreen driver: no window shown (tests)
  double history_mib = 256;     // the time slider's frames: at most this much memory
};

// Opens the window, runs the scene in it and goes on live until the window is closed;
// returns the exit status. Throws NoDisplay without a display and
// std::runtime_error when no window can be opened.
int show(const ViewOptions& options);

}  // namespace adl::window
