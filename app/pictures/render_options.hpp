#pragma once
// What a run command draws and where (--frames, --png, --movie, --layout, --size, --units,
// --frame-every, --fps, --follow; parsed by app/cli.cpp).
#include <string>

namespace adl::app {

// Empty paths mean "not wanted".
struct RenderOptions {
  std::string frames_dir, png_path, movie_path;
  std::string layout = "profiles";
  int width = 1280, height = 720;
  bool physical_units = false;  // --units physical: AU, kg/m^3, nT, km/s
  long frame_every = 0;         // steps between frames; 0: one frame per output time
  int fps = 10;                 // movie frames per second
  long follow_ion = -1;         // --follow ID (sph): ringed on every frame, history written
  bool wanted() const { return !frames_dir.empty() || !png_path.empty() || !movie_path.empty(); }
};

}  // namespace adl::app
