#include "app/pictures/picture_output.hpp"

#include <cstdio>
#include <stdexcept>

namespace adl::app {

PictureOutput::PictureOutput(const RenderOptions& options, std::string command)
    : options_(options), command_(std::move(command)) {
  if (!options_.wanted()) return;
  layout_ = render::parse_layout(options_.layout);
  renderer_ = std::make_unique<render::Renderer>(options_.width, options_.height);
  if (!options_.frames_dir.empty())
    frames_ = std::make_unique<render::PngSequence>(options_.frames_dir, command_ + "_");
  if (!options_.movie_path.empty()) {
    try {
      movie_ = std::make_unique<render::MovieWriter>(options_.movie_path, options_.width,
                                                     options_.height,
                                                     render::MovieOptions{options_.fps});
    } catch (const render::OutputError& e) {
      std::fprintf(stderr, "adlayer %s: %s; going on without the movie\n", command_.c_str(), e.what());
      movie_error_ = e.what();
    }
  }
}

void PictureOutput::add(const render::FrameData& frame) {
  if (!renderer_) return;
  const render::Image& image = renderer_->render(frame, layout_);
  if (frames_) frames_->write(image);
  if (movie_) {
    try {
      movie_->add(image);
    } catch (const render::OutputError& e) {
      std::fprintf(stderr, "adlayer %s: %s; going on without the movie\n", command_.c_str(), e.what());
      movie_error_ = e.what();
      movie_.reset();
    }
  }
  if (!options_.png_path.empty()) last_ = image;
}

void PictureOutput::finish() {
  if (!renderer_) return;
  const char* name = command_.c_str();
  if (!options_.png_path.empty() && !last_.rgba.empty()) {
    render::write_png(options_.png_path, last_);
    std::printf("%s: wrote the last frame to %s\n", name, options_.png_path.c_str());
  }
  if (frames_) {
    frames_->finish();
    std::printf("%s: wrote %d frames to %s\n", name, frames_->count(), options_.frames_dir.c_str());
  }
  if (movie_) {
    try {
      movie_->finish();
      std::printf("%s: wrote a %d-frame movie to %s\n", name, movie_->frames(), movie_->path().c_str());
    } catch (const render::OutputError& e) {
      movie_error_ = e.what();
    }
    movie_.reset();
  }
  if (!movie_error_.empty())
    throw std::runtime_error("--movie: " + options_.movie_path + " was not written: " + movie_error_);
}

}  // namespace adl::app
