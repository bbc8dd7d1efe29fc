#pragma once
// What a run command draws and where (--frames, --png, --movie, --layout, --size, --units,
// --frame-dt, --frame-count, --frame-every, --fps, --follow; parsed by app/cli.cpp).
#include <string>

namespace adl::app {

// Empty paths mean "not wanted". The frames of --frames and --movie are evenly spaced in t~
// from the run's start to its last output time (app/pictures/frame_schedule.hpp): every
// frame_dt of t~, or frame_count frames, or by default kDefaultMovieSeconds of movie at fps.
struct RenderOptions {
  std::string frames_dir, png_path, movie_path;
  std::string layout = "profiles";
  int width = 1280, height = 720;
  bool physical_units = false;  // --units physical: AU, kg/m^3, nT, km/s
  std::string frame_dt_spec;    // --frame-dt as given (t~, or years with a 'yr' suffix)
  double frame_dt = 0;          // t~ between frames; 0: from frame_count
  long frame_count = 0;         // frames over the run; 0: the default
  long frame_every = 0;         // steps between frames (sph; not evenly spaced in t~)
  int fps = 25;                 // movie frames per second
  static constexpr double kDefaultMovieSeconds = 5;
  long follow_ion = -1;         // --follow ID (sph): ringed on every frame, history written
  bool wanted() const { return !frames_dir.empty() || !png_path.empty() || !movie_path.empty(); }
  bool animated() const { return !frames_dir.empty() || !movie_path.empty(); }
};

}  // namespace adl::app
