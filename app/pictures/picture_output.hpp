#pragma once
// The picture outputs of a run command (--frames, --movie, --png; see RenderOptions):
// construct once with the run's span, let advance_to() take the solver through the frame
// times (FrameSchedule: evenly spaced in t~), finish() at the end. The movie's frames go
// to an encoder thread (render/movie.hpp) while the run goes on. A missing or failing
// ffmpeg is a message on stderr and the run goes on; finish() then throws, so the command
// exits 1 like a failed --png, and no movie file is left.
#include <functional>
#include <memory>
#include <string>

#include "app/pictures/frame_schedule.hpp"
#include "app/pictures/render_options.hpp"
#include "render/frame.hpp"
#include "render/frame_data.hpp"
#include "render/output.hpp"

namespace adl::app {

class PictureOutput {
 public:
  using FrameFn = std::function<render::FrameData()>;  // the frame of the solver's state now
  // Frames from t_start to t_end, the run's start and its last output time; yr_per_tilde
  // is the run's clock (the movie's M_frames.csv and the PNGs' DIR/<command>_frames.csv list
  // each frame's t~ and years).
  PictureOutput(const RenderOptions& options, std::string command, double t_start = 0,
                double t_end = 0, double yr_per_tilde = 0);
  bool wanted() const { return bool(renderer_); }
  const FrameSchedule& schedule() const { return schedule_; }
  // Advances to t through the frame times before it: advance(t_k) then a frame of
  // frame() for each; a frame time within 1e-9 (relative) of t is drawn at t.
  void advance_to(double t, const std::function<void(double)>& advance, const FrameFn& frame);
  // A frame outside the schedule (--frame-every: every K steps).
  void add(const render::FrameData& frame, double t);
  // Writes --png (the state at t_end: the last frame when it was drawn there, else
  // final()), waits for the PNG sequence, closes the movie; prints what it wrote and
  // where the time went. A movie that failed (ffmpeg missing or failing, a broken pipe,
  // an unwritable path) throws std::runtime_error here, after the other outputs are
  // written: the command exits 1.
  void finish(const FrameFn& final);

 private:
  void movie_failed(const std::string& why);
  RenderOptions options_;
  std::string command_;
  FrameSchedule schedule_;
  long next_ = 0;  // the next frame of the schedule
  double t_end_ = 0, yr_per_tilde_ = 0;
  std::vector<double> movie_times_, frame_times_;  // t~ of the movie's frames, of the PNGs
  render::Layout layout_ = render::Layout::Profiles;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::PngSequence> frames_;
  std::unique_ptr<render::MovieWriter> movie_;
  render::Image last_;
  double last_t_ = -1;               // t~ of last_
  double build_s_ = 0, render_s_ = 0;  // seconds building and rendering the frames
  long drawn_ = 0;
  std::string movie_error_;  // why the movie failed ("" = it did not)
};

}  // namespace adl::app
