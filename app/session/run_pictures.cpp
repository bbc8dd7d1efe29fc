#include "app/session/run_pictures.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "app/pictures/frame_schedule.hpp"
#include "app/pictures/hud_units.hpp"
#include "app/pictures/layer2d_map.hpp"
#include "app/pictures/paper_figures.hpp"
#include "app/pictures/profile_frames.hpp"
#include "app/pictures/sph_frame.hpp"
#include "solver/sph/sph_solver.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::app {

RunPictures::RunPictures() = default;
RunPictures::~RunPictures() {
  if (!movie_) return;
  try {
    const std::string path = movie_->path();
    const int n = movie_stop();
    std::printf("the session ended with a movie recording: wrote its %d frames to %s\n", n, path.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
  }
}

void RunPictures::set_size(int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw std::runtime_error("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is not allowed: width and height in [16, 8192]");
  if (movie_) throw std::runtime_error("cannot change the frame size while a movie is recording");
  if (renderer_ && (renderer_->width() != width || renderer_->height() != height)) renderer_.reset();
  width_ = width, height_ = height;
}

render::Renderer& RunPictures::renderer() {
  if (!renderer_) renderer_ = std::make_unique<render::Renderer>(width_, height_);
  return *renderer_;
}

IonTracker& RunPictures::tracker() {
  if (!trails_) trails_ = std::make_unique<IonTracker>();
  return *trails_;
}

render::FrameData RunPictures::build(Run& run) {
  render::FrameData f = build_frame(run);
  if (physical_) hud_in_physical_units(f.hud, run.clock_units());
  return f;
}

render::FrameData RunPictures::build_frame(Run& run) {
  Solver& s = run.solver();
  if (const auto* sph_solver = dynamic_cast<const sph::SphSolver*>(&s)) {
    std::vector<std::pair<std::string, Profile>> refs;
    for (Solver* r : run.references()) refs.emplace_back(r->name() + " (reference)", r->profile());
    std::vector<std::string> log;
    for (const auto& e : run.log()) log.push_back(e.text);
    if (log.size() > 8) log.erase(log.begin(), log.end() - 8);
    render::FrameData f = sph_frame(*sph_solver, run.params(), run.clock_units(), physical_, refs,
                                    run.initial_profile(), run.first_diagnostics(), log, &tracker());
    for (const auto& m : tracker().take_messages()) run.note(m);
    return f;
  }
  const Profile now = s.profile();
  std::vector<Profile> refs;
  for (Solver* r : run.references()) refs.push_back(r->profile());
  std::vector<ProfileCurve> curves;
  for (size_t i = 0; i < refs.size(); ++i)
    curves.push_back({run.references()[i]->name() + " (reference)", &refs[i],
                      render::palette::reference_shade(i), render::SeriesStyle::Line, 1.5f});
  std::vector<std::string> log;
  const auto& entries = run.log();
  for (size_t i = entries.size() > 8 ? entries.size() - 8 : 0; i < entries.size(); ++i) {
    char t[48];
    std::snprintf(t, sizeof t, "t~=%.4g: ", entries[i].t_tilde);
    log.push_back(t + entries[i].text);
  }
  render::FrameData f = solver_frame(s.name(), run.params(), run.clock_units(), physical_,
                                     run.initial_profile(), now,
                                     s.diagnostics(), run.first_diagnostics(), log, curves);
  // The live error against each reference, over the cloud |z| <= 4.5 z_inf (splash-style L1
  // and the relative integral form).
  size_t at = std::min<size_t>(1, f.hud.size());
  for (size_t i = 0; i < refs.size(); ++i)
    f.hud.insert(f.hud.begin() + long(at++), {"B vs " + run.references()[i]->name(),
                                              b_error_line(now, refs[i], run.params()), true});
  return f;
}

render::Image RunPictures::picture(Run& run, const std::string& layout) {
  if (const auto* layer2d = dynamic_cast<const sph2d::Sph2dSolver*>(&run.solver())) {
    Layer2dMapOptions o = parse_layer2d_map_spec(layout);
    o.physical = physical_;
    o.threads = std::max(1, layer2d->config().threads);
    Layer2dReferences refs;
    for (Solver* r : run.references()) refs.emplace_back(r->name() + " (reference)", r->profile());
    return layer2d_map_picture(renderer(), *layer2d, run.params(), o, refs);
  }
  return renderer().render(build(run), render::parse_layout(layout));
}

void RunPictures::frame(Run& run, const std::string& path, const std::string& layout) {
  render::write_png(path, picture(run, layout));
}

void RunPictures::movie_start(const std::string& path, int fps, const std::string& layout) {
  if (movie_) throw std::runtime_error("a movie is already recording to " + movie_->path());
  if (fps < 1 || fps > 120) throw std::runtime_error("movie fps must be in [1, 120]");
  if (layout.rfind("map:", 0) == 0)  // checked now, drawn for a 2D layer
    parse_layer2d_map_spec(layout);
  else
    render::parse_layout(layout);
  movie_spec_ = layout;
  render::MovieOptions opt;
  opt.fps = fps;
  movie_ = std::make_unique<render::MovieWriter>(path, width_, height_, opt);
  movie_times_.clear();
}

void RunPictures::movie_frame(Run& run) {
  if (!movie_) throw std::runtime_error("no movie is recording: call movie_start(path) first");
  movie_->add(picture(run, movie_spec_));
  movie_times_.push_back(run.time());
  movie_yr_per_tilde_ = run.clock_units().time / si::yr;
}

int RunPictures::movie_stop() {
  if (!movie_) throw std::runtime_error("no movie is recording");
  const int n = movie_->frames();
  auto m = std::move(movie_);
  m->finish();
  write_frame_times(frame_times_path(m->path()), movie_times_, movie_yr_per_tilde_);
  return n;
}

bool RunPictures::recording() const { return bool(movie_); }

void RunPictures::paper_figure(int n, Run& run, const std::string& path) {
  auto write = [&](const render::FrameData& figure, const FigureFormat& format) {
    render::Renderer r(format.width, format.height);
    render::write_png(path, r.render(figure, format.layout));
  };
  if (n == 1) {
    write(paper_fig1(run.params()), kFig1Format);
    return;
  }
  if (n == 2) {
    const auto fd = make_solver("fd", run.params());
    std::vector<Profile> profiles;
    for (double t : paper_fig2_times()) {
      fd->advance_to(t);
      profiles.push_back(fd->profile());
    }
    write(paper_fig2(profiles), kFig2Format);
    return;
  }
  if (n == 3) {  // the paper's run: t = 0 and 5.65e4 yr
    const double t1 = 5.65e4 * si::yr / run.params().tilde_units().time;
    sph::SphSolver sph_solver(run.params());
    const auto fd = make_solver("fd", run.params());
    const Profile s0 = sph_solver.profile(), f0 = fd->profile();
    sph_solver.advance_to(t1);
    fd->advance_to(t1);
    write(paper_fig3(s0, sph_solver.profile(), f0, fd->profile(), run.params()), kFig3Format);
    return;
  }
  throw std::runtime_error("paper_figure: figure " + std::to_string(n) + " is not known; allowed are 1, 2, 3");
}

}  // namespace adl::app
