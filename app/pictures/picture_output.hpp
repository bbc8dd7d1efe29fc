#pragma once
// The picture outputs of a run command (--frames, --png, --movie; see RenderOptions):
// construct once, add() a frame per output time (or every K steps), finish() at the
// end. A missing or failing ffmpeg is a message on stderr and the run goes on; finish()
// then throws, so the command exits 1 like a failed --png.
#include <memory>
#include <string>

#include "app/pictures/render_options.hpp"
#include "render/frame.hpp"
#include "render/frame_data.hpp"
#include "render/output.hpp"

namespace adl::app {

class PictureOutput {
 public:
  PictureOutput(const RenderOptions& options, std::string command);
  bool wanted() const { return bool(renderer_); }
  void add(const render::FrameData& frame);
  // Writes --png, waits for the PNG sequence, closes the movie; prints what it wrote. A
  // movie that failed (ffmpeg missing, a broken pipe, an unwritable path) throws
  // std::runtime_error here, after the other outputs are written: the command exits 1.
  void finish();

 private:
  RenderOptions options_;
  std::string command_;
  render::Layout layout_ = render::Layout::Profiles;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::PngSequence> frames_;
  std::unique_ptr<render::MovieWriter> movie_;
  render::Image last_;
  std::string movie_error_;  // why the movie failed ("" = it did not)
};

}  // namespace adl::app
