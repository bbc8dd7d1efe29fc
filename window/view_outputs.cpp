#include "window/view_outputs.hpp"

#include <cstdio>
#include <filesystem>

#include "solver/io/csv.hpp"

namespace adl::window {

void print_frame_text(const render::FrameData& f) {
  std::printf("view: frame %s\n", f.title.c_str());
  for (const auto& p : f.panels) std::printf("view: axes %s | %s\n", p.x.title.c_str(), p.y.title.c_str());
  for (const auto& h : f.hud) std::printf("view: hud %s = %s\n", h.key.c_str(), h.value.c_str());
}

ViewOutputs::ViewOutputs(std::string out_dir, int movie_width, int movie_height, render::Layout layout)
    : out_dir_(std::move(out_dir)), movie_width_(movie_width), movie_height_(movie_height), layout_(layout) {}
ViewOutputs::~ViewOutputs() { stop_movie(); }

std::string ViewOutputs::name(double t_tilde, const std::string& extension) const {
  const std::string file = "view_t" + io::time_label(t_tilde) + "." + extension;
  return (std::filesystem::path(out_dir_) / file).string();
}

void ViewOutputs::png(app::Run& run, double t_tilde, const render::Image& frame) {
  const std::string path = name(t_tilde, "png");
  try {
    render::write_png(path, frame);
    run.note("frame written to " + path);
  } catch (const std::exception& e) {
    std::printf("view: %s\n", e.what());
  }
}

void ViewOutputs::snapshot(app::Run& run) {
  if (!run.has_solver()) return;
  const std::string path = name(run.time(), "h5");
  try {
    run.note("snapshot " + path);
    run.save_snapshot(path);
  } catch (const std::exception& e) {
    std::printf("view: %s\n", e.what());
  }
}

void ViewOutputs::start_movie(app::Run& run) {
  const std::string path = name(run.time(), "mp4");
  try {
    if (!movie_renderer_) movie_renderer_ = std::make_unique<render::Renderer>(movie_width_, movie_height_);
    render::MovieOptions options;
    options.fps = 30;
    movie_ = std::make_unique<render::MovieWriter>(path, movie_width_, movie_height_, options);
    run.note("recording a movie to " + path);
  } catch (const std::exception& e) {
    std::printf("view: %s\n", e.what());
  }
}

void ViewOutputs::movie_frame(const render::FrameData& frame) {
  if (!movie_) return;
  try {
    movie_->add(movie_renderer_->render(frame, layout_));
  } catch (const std::exception& e) {
    std::printf("view: %s; the movie stops\n", e.what());
    movie_.reset();
  }
}

void ViewOutputs::stop_movie() {
  if (!movie_) return;
  try {
    movie_->finish();
    std::printf("view: wrote a %d-frame movie to %s\n", movie_->frames(), movie_->path().c_str());
  } catch (const std::exception& e) {
    std::printf("view: %s\n", e.what());
  }
  movie_.reset();
}

}  // namespace adl::window
