#pragma once
// What the window writes (docs/window.md): the shown frame as a PNG, an HDF5 snapshot, and a
// movie of the frames from now on, drawn at a fixed size of its own (the window may resize).
#include <memory>
#include <string>

#include "app/session/run.hpp"
#include "render/frame.hpp"
#include "render/output.hpp"

namespace adl::window {

// What the frame says, on standard output (tests, demonstrations): "view: frame TITLE",
// "view: axes X | Y" per panel, "view: hud KEY = VALUE" per heads-up line.
void print_frame_text(const render::FrameData& frame);

class ViewOutputs {
 public:
  ViewOutputs(std::string out_dir, int movie_width, int movie_height, render::Layout layout);
  ~ViewOutputs();
  // OUT/view_t<T>.<extension>
  std::string name(double t_tilde, const std::string& extension) const;
  // Each notes what it wrote in the run's log; failures are printed, the window goes on.
  void png(app::Run& run, double t_tilde, const render::Image& frame);
  void snapshot(app::Run& run);
  void start_movie(app::Run& run);
  void movie_frame(const render::FrameData& frame);
  void stop_movie();
  bool recording() const { return bool(movie_); }

 private:
  std::string out_dir_;
  int movie_width_, movie_height_;
  render::Layout layout_;
  std::unique_ptr<render::Renderer> movie_renderer_;
  std::unique_ptr<render::MovieWriter> movie_;
};

}  // namespace adl::window
