#pragma once
// Pictures of a Run for scenes and the console: frame() PNGs and movies of the main
// solver with its references and its initial state (app/frames.hpp builds the panels).
#include <memory>
#include <string>

#include "app/run.hpp"

#ifdef ADL_HAVE_RENDER
#include "render/frame.hpp"
#include "render/frame_data.hpp"
#include "render/output.hpp"
#endif

namespace adl::app {

class RunPictures {
 public:
  RunPictures();
  ~RunPictures();
  // Each throws std::runtime_error with a clear message (no renderer built, no ffmpeg, ...).
  void set_size(int width, int height);
  void set_physical_units(bool physical) { physical_ = physical; }
  void frame(Run& run, const std::string& path, const std::string& layout);
  void movie_start(const std::string& path, int fps, const std::string& layout);
  void movie_frame(Run& run);
  int movie_stop();  // frames written
  // The paper's figure n (1: initial layer; 2: fd at t~ = 0, 3, 5, 10, 20) from the run's
  // parameters, in its own layout and size (as `adlayer figures` draws it).
  void paper_figure(int n, Run& run, const std::string& path);
  bool recording() const;

 private:
#ifdef ADL_HAVE_RENDER
  render::FrameData build(Run& run) const;
  render::Renderer& renderer();
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::MovieWriter> movie_;
  render::Layout movie_layout_ = render::Layout::Profiles;
#endif
  int width_ = 1280, height_ = 720;
  bool physical_ = false;
};

}  // namespace adl::app
