#pragma once
// The picture outputs of a run command (--frames, --png, --movie; see RenderOptions):
// construct once, add() a frame per output time (or every K steps), finish() at the
// end. A missing or failing ffmpeg is a message on stderr and the run goes on.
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
  // Writes --png, waits for the PNG sequence, closes the movie; prints what it wrote.
  void finish();

 private:
  RenderOptions options_;
  std::string command_;
  render::Layout layout_ = render::Layout::Profiles;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::PngSequence> frames_;
  std::unique_ptr<render::MovieWriter> movie_;
  render::Image last_;
};

}  // namespace adl::app
