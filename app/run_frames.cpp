#include "app/run_frames.hpp"

#include <cstdio>
#include <stdexcept>

#ifdef ADL_HAVE_RENDER
#include "app/frames.hpp"
#include "solver/norms.hpp"
#endif

namespace adl::app {

RunPictures::RunPictures() = default;
RunPictures::~RunPictures() = default;

void RunPictures::set_size(int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw std::runtime_error("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is not allowed: width and height in [16, 8192]");
#ifdef ADL_HAVE_RENDER
  if (movie_) throw std::runtime_error("cannot change the frame size while a movie is recording");
  if (renderer_ && (renderer_->width() != width || renderer_->height() != height)) renderer_.reset();
#endif
  width_ = width, height_ = height;
}

#ifdef ADL_HAVE_RENDER
render::Renderer& RunPictures::renderer() {
  if (!renderer_) renderer_ = std::make_unique<render::Renderer>(width_, height_);
  return *renderer_;
}

render::FrameData RunPictures::build(Run& run) const {
  Solver& s = run.solver();
  const Profile now = s.profile();
  std::vector<Profile> refs;
  for (Solver* r : run.references()) refs.push_back(r->profile());
  std::vector<ProfileCurve> curves;
  for (size_t i = 0; i < refs.size(); ++i)
    curves.push_back({run.references()[i]->name() + " (reference)", &refs[i],
                      render::palette::cycle(i + 1), render::SeriesStyle::Line, 1.5f});
  std::vector<std::string> log;
  const auto& entries = run.log();
  for (size_t i = entries.size() > 8 ? entries.size() - 8 : 0; i < entries.size(); ++i) {
    char t[48];
    std::snprintf(t, sizeof t, "t~=%.4g: ", entries[i].t_tilde);
    log.push_back(t + entries[i].text);
  }
  render::FrameData f = solver_frame(s.name(), run.params(), physical_, run.initial_profile(), now,
                                     s.diagnostics(), run.first_diagnostics(), log, curves);
  // The live error against each reference, over the cloud |z| <= 4.5 z_inf (splash-style L1
  // and the relative integral form).
  NormWindow w;
  w.z_max = 4.5 * (1.0 + run.params().real("alpha0"));
  for (size_t i = 0; i < refs.size(); ++i) {
    const ErrorNorms n = error_norms(now.z, now.B, refs[i].z, refs[i].B, w);
    f.hud.push_back({"B vs " + run.references()[i]->name(),
                     "L1 " + short_number(n.L1, 3) + "  L1_rel " + short_number(n.L1_rel, 3) +
                         "  Linf " + short_number(n.Linf, 3)});
  }
  return f;
}

void RunPictures::frame(Run& run, const std::string& path, const std::string& layout) {
  const render::Layout l = render::parse_layout(layout);
  render::write_png(path, renderer().render(build(run), l));
}

void RunPictures::movie_start(const std::string& path, int fps, const std::string& layout) {
  if (movie_) throw std::runtime_error("a movie is already recording to " + movie_->path());
  if (fps < 1 || fps > 120) throw std::runtime_error("movie fps must be in [1, 120]");
  movie_layout_ = render::parse_layout(layout);
  render::MovieOptions opt;
  opt.fps = fps;
  movie_ = std::make_unique<render::MovieWriter>(path, width_, height_, opt);
}

void RunPictures::movie_frame(Run& run) {
  if (!movie_) throw std::runtime_error("no movie is recording: call movie_start(path) first");
  movie_->add(renderer().render(build(run), movie_layout_));
}

int RunPictures::movie_stop() {
  if (!movie_) throw std::runtime_error("no movie is recording");
  const int n = movie_->frames();
  auto m = std::move(movie_);
  m->finish();
  return n;
}

bool RunPictures::recording() const { return bool(movie_); }

void RunPictures::paper_figure(int n, Run& run, const std::string& path) {
  if (n == 1) {
    render::Renderer r(1100, 960);
    render::write_png(path, r.render(paper_fig1(run.params()), render::Layout::PaperFig1));
    return;
  }
  if (n == 2) {
    const auto fd = make_solver("fd", run.params());
    std::vector<Profile> profiles;
    for (double t : {0.0, 3.0, 5.0, 10.0, 20.0}) {
      fd->advance_to(t);
      profiles.push_back(fd->profile());
    }
    render::Renderer r(1400, 700);
    render::write_png(path, r.render(paper_fig2(profiles), render::Layout::PaperFig2));
    return;
  }
  throw std::runtime_error("paper_figure: figure " + std::to_string(n) + " is not known; allowed are 1, 2");
}

#else
namespace {
[[noreturn]] void no_renderer() {
  throw std::runtime_error("this adlayer was built without the renderer (OSMesa, Dear ImGui)");
}
}  // namespace
void RunPictures::frame(Run&, const std::string&, const std::string&) { no_renderer(); }
void RunPictures::movie_start(const std::string&, int, const std::string&) { no_renderer(); }
void RunPictures::movie_frame(Run&) { no_renderer(); }
int RunPictures::movie_stop() { no_renderer(); }
bool RunPictures::recording() const { return false; }
void RunPictures::paper_figure(int, Run&, const std::string&) { no_renderer(); }
#endif

}  // namespace adl::app
