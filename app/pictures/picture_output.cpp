#include "app/pictures/picture_output.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace adl::app {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
}  // namespace

PictureOutput::PictureOutput(const RenderOptions& options, std::string command, double t_start,
                             double t_end, double yr_per_tilde)
    : options_(options), command_(std::move(command)), t_end_(t_end), yr_per_tilde_(yr_per_tilde) {
  if (!options_.wanted()) return;
  if (options_.frame_every == 0) schedule_ = FrameSchedule::from(options_, t_start, t_end);
  layout_ = render::parse_layout(options_.layout);
  renderer_ = std::make_unique<render::Renderer>(options_.width, options_.height);
  if (!options_.frames_dir.empty())
    frames_ = std::make_unique<render::PngSequence>(options_.frames_dir, command_ + "_");
  if (!options_.movie_path.empty()) {
    try {
      render::MovieOptions movie;
      movie.fps = options_.fps;
      movie_ = std::make_unique<render::MovieWriter>(options_.movie_path, options_.width,
                                                     options_.height, movie);
    } catch (const render::OutputError& e) {
      movie_failed(e.what());
    }
  }
}

void PictureOutput::movie_failed(const std::string& why) {
  std::fprintf(stderr, "adlayer %s: %s; going on without the movie\n", command_.c_str(), why.c_str());
  movie_error_ = why;
}

void PictureOutput::advance_to(double t, const std::function<void(double)>& advance,
                               const FrameFn& frame) {
  const double tolerance = 1e-9 * std::max(1.0, std::fabs(t));
  while (wanted() && next_ < schedule_.count() && schedule_.time(next_) <= t + tolerance) {
    const double t_frame = std::min(schedule_.time(next_), t);
    advance(t_frame);
    const auto start = Clock::now();
    const render::FrameData f = frame();
    build_s_ += seconds_since(start);
    add(f, t_frame);
    ++next_;
  }
  advance(t);
}

void PictureOutput::add(const render::FrameData& frame, double t) {
  if (!renderer_) return;
  const auto start = Clock::now();
  const render::Image& image = renderer_->render(frame, layout_);
  render_s_ += seconds_since(start);
  ++drawn_;
  if (frames_) {
    frames_->write(image);
    frame_times_.push_back(t);
  }
  if (movie_) {
    try {
      movie_->add(image);
      movie_times_.push_back(t);
    } catch (const render::OutputError&) {
      try {
        movie_->finish();  // the full reason, with ffmpeg's own message
      } catch (const render::OutputError& e) {
        movie_failed(e.what());
      }
      movie_.reset();
    }
  }
  if (!options_.png_path.empty() && t >= t_end_ - 1e-9 * std::max(1.0, t_end_)) {
    last_ = image;
    last_t_ = t;
  }
}

void PictureOutput::finish(const FrameFn& final) {
  if (!renderer_) return;
  const char* name = command_.c_str();
  if (!options_.png_path.empty()) {
    if (last_t_ < 0) last_ = renderer_->render(final(), layout_);  // no frame was drawn at the end
    render::write_png(options_.png_path, last_);
    std::printf("%s: wrote the last frame to %s\n", name, options_.png_path.c_str());
  }
  if (frames_) {
    frames_->finish();
    const std::string times = options_.frames_dir + "/" + command_ + "_frames.csv";
    write_frame_times(times, frame_times_, yr_per_tilde_);
    std::printf("%s: wrote %d frames and their times (%s) to %s\n", name, frames_->count(),
                times.c_str(), options_.frames_dir.c_str());
  }
  if (movie_) {
    const double waited = movie_->wait_seconds();
    try {
      const auto start = Clock::now();
      movie_->finish();
      const double end_s = seconds_since(start);
      const std::string times = frame_times_path(movie_->path());
      write_frame_times(times, movie_times_, yr_per_tilde_);
      std::printf("%s: wrote a %d-frame movie to %s and its frame times to %s (%.1f s of movie; "
                  "frames built in %.2f s, rendered in %.2f s; %.2f s waiting for the encoder, "
                  "%.2f s for its end)\n",
                  name, movie_->frames(), movie_->path().c_str(), times.c_str(),
                  double(movie_->frames()) / options_.fps, build_s_, render_s_, waited, end_s);
    } catch (const render::OutputError& e) {
      movie_failed(e.what());
    }
    movie_.reset();
  }
  if (!movie_error_.empty())
    throw std::runtime_error("--movie: " + options_.movie_path + " was not written: " + movie_error_);
}

}  // namespace adl::app
