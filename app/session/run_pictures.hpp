#pragma once
// Pictures of a Run for scenes, the console and the window: frame() PNGs and movies of the
// main solver with its references and its initial state, and the paper's figures from the
// run's parameters (app/pictures/ builds the frames).
#include <memory>
#include <string>
#include <vector>

#include "app/session/run.hpp"
#include "render/frame.hpp"
#include "render/frame_data.hpp"
#include "render/output.hpp"

namespace adl::app {

class IonTracker;

class RunPictures {
 public:
  RunPictures();
  ~RunPictures();  // a movie still recording is finished (as movie_stop() would)
  // Each throws std::runtime_error with a clear message (no renderer built, no ffmpeg, ...).
  void set_size(int width, int height);
  void set_physical_units(bool physical) { physical_ = physical; }
  void frame(Run& run, const std::string& path, const std::string& layout);
  // A movie through ffmpeg (render/movie.hpp: encoded by a thread while the run goes on).
  void movie_start(const std::string& path, int fps, const std::string& layout);
  void movie_frame(Run& run);
  // Finishes the movie and writes its frame times beside it (M_frames.csv: t~ and years of
  // the run's clock); returns the frames written. A failed ffmpeg throws, no file is left.
  int movie_stop();
  // The paper's figure n (1: initial layer; 2: fd at t~ = 0, 3, 5, 10, 20; 3: sph and fd B(z)
  // at t = 0 and 5.65e4 yr) from the run's
  // parameters, in its own layout and size (as `adlayer figures` draws it).
  void paper_figure(int n, Run& run, const std::string& path);
  bool recording() const;
  // The frame of the run's current state, as frame() and movie_frame() draw it (adlayer
  // view shows it too).
  // With physical units the heads-up lines too (app/pictures/hud_units.hpp).
  render::FrameData build(Run& run);
  // The SPH frames' ion tracker (trails, escaped ions, the followed ion); its state-change
  // messages go to the run's log as frames are built.
  IonTracker& tracker();

 private:
  render::FrameData build_frame(Run& run);
  render::Renderer& renderer();
  // The picture of the run's state in a layout: the 2D layer's map, else build()'s frame.
  render::Image picture(Run& run, const std::string& layout);
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::MovieWriter> movie_;
  std::string movie_spec_;  // the layout as given (a 2D layer's map: parse_layer2d_map_spec)
  std::vector<double> movie_times_;  // t~ of each frame
  double movie_yr_per_tilde_ = 0;
  int width_ = 1280, height_ = 720;
  bool physical_ = false;
  std::unique_ptr<IonTracker> trails_;  // the SPH frames' ion tracker
};

}  // namespace adl::app
