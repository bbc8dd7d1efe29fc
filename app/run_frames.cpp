#include "app/run_frames.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "app/frames.hpp"
#include "solver/norms.hpp"
#include "solver/sph/sph_solver.hpp"

namespace adl::app {

namespace {
std::string error_line(const Profile& now, const Profile& ref, double alpha0) {
  NormWindow w;
  w.z_max = 4.5 * (1.0 + alpha0);
  const ErrorNorms n = error_norms(now.z, now.B, ref.z, ref.B, w);
  return "L_1 " + short_number(n.L1, 3) + "  L_{1,rel} " + short_number(n.L1_rel, 3) + "  L_∞ " +
         short_number(n.Linf, 3);
}

render::ParticleRow particle_row(const sph::ParticleTable& t, const std::string& label,
                                 render::Color color, double z_scale) {
  render::ParticleRow row;
  row.label = label;
  row.color = color;
  for (size_t k = 0; k < t.z.size(); ++k) {
    row.z.push_back(t.z[k] * z_scale);
    uint8_t f = 0;
    if (t.flag[k] == int(sph::Flag::Boundary)) f |= render::kParticleBoundary;
    if (t.flag[k] == int(sph::Flag::Bared)) f |= render::kParticleBared;
    if (t.flag[k] == int(sph::Flag::Envelope)) f |= render::kParticleEscaped;
    row.flags.push_back(f);
  }
  return row;
}
}  // namespace

render::FrameData sph_frame(const sph::SphSolver& s, const Params& params, const TildeUnits& u,
                            bool physical,
                            const std::vector<std::pair<std::string, Profile>>& references,
                            const Profile& initial, const Diagnostics& first,
                            const std::vector<std::string>& log, ParticleTrails* ion_trails) {
  const Profile now = s.profile();
  const Diagnostics d = s.diagnostics();
  const PlotUnits units{physical, u};
  std::vector<ProfileCurve> curves = {
      {"sph ions  t̃ = " + short_number(now.t_tilde), &now, render::palette::blue,
       render::SeriesStyle::Points, 2.5f}};
  for (size_t i = 0; i < references.size(); ++i)
    curves.push_back({references[i].first, &references[i].second, render::palette::cycle(i + 1),
                      render::SeriesStyle::Line, 1.5f});
  if (now.t_tilde > 0)
    curves.push_back({"t̃ = 0", &initial, render::palette::grey, render::SeriesStyle::Dashed, 1.2f});
  render::FrameData f;
  f.title = "adlayer sph    t̃ = " + short_number(now.t_tilde) + "   (" +
            short_number(now.t_tilde * u.time / si::yr) + " yr)   N = " +
            std::to_string(params.integer("sph_particles"));
  ProfilePanels panel_options;  // "out of cloud" beyond the run's own cloud edge
  panel_options.cloud_edge_zinf = params.real("sph_cloud_edge");
  panel_options.z_max_zinf = panel_options.cloud_edge_zinf + 1.5;  // 6 z_inf by default
  f.panels = profile_panels(curves, units, params.real("alpha0"), panel_options);
  if (auto p = temperature_panel(now, "sph ions", units, f.panels)) f.panels.push_back(*p);
  const double z_scale = units.z(1.0);
  const double z_inf = 1.0 + params.real("alpha0");
  f.particles.title = "particles";
  f.particles.x.title = units.z_title();
  const double zmax = (params.real("sph_cloud_edge") + 1.0) * z_inf * z_scale;
  f.particles.x.min = -zmax, f.particles.x.max = zmax;
  const double edge = params.real("sph_cloud_edge") * z_inf * z_scale;
  f.particles.shaded = {{-zmax, -edge}, {edge, zmax}};
  render::ParticleRow ions = particle_row(s.ion_table(), "ions", render::palette::vermillion, z_scale);
  if (ion_trails) ion_trails->update(ions);
  // ions that left the layer in the last 0.05 t~: marked where they left (they are no longer
  // particles of the run; the events keep time, id and place)
  constexpr double kEscapeMarkerWindow = 0.05;  // t~
  for (const auto& e : s.bared_events())
    if (e.t_tilde > now.t_tilde - kEscapeMarkerWindow) {
      ions.z.push_back(e.z_tilde * z_scale);
      ions.flags.push_back(render::kParticleEscaped);
    }
  f.particles.rows = {ions, particle_row(s.neutral_table(), "neutrals", render::palette::blue, z_scale)};
  f.hud_title = "sph state";
  f.hud = hud_lines(now.t_tilde, d, first, params);
  // The live error first, where it cannot be cut off.
  size_t at = std::min<size_t>(1, f.hud.size());
  for (const auto& [name, ref] : references)
    f.hud.insert(f.hud.begin() + long(at++), {"B vs " + name, error_line(now, ref, params.real("alpha0"))});
  f.log = log;
  return f;
}

render::FrameData paper_fig3(const Profile& sph0, const Profile& sph1, const Profile& fd0,
                             const Profile& fd1, const Params& params) {
  const PlotUnits units{true, params.tilde_units()};
  render::Panel p;
  p.title = "magnetic field, two-fluid SPH (points) and finite differences (lines)";
  p.x.title = units.z_title();
  p.y.title = units.B_title();
  auto series = [&](const Profile& pr, render::SeriesStyle style, render::Color c, const std::string& label) {
    render::Series s;
    s.label = label;
    s.style = style;
    s.color = c;
    s.width = style == render::SeriesStyle::Points ? 2.5f : 2.0f;
    for (size_t k = 0; k < pr.size(); ++k)
      if (pr.z[k] <= 4.5 * (1.0 + params.real("alpha0"))) {
        s.x.push_back(units.z(pr.z[k]));
        s.y.push_back(units.B(pr.B[k]));
      }
    return s;
  };
  const std::string t1 = short_number(sph1.t_tilde * params.tilde_units().time / si::yr, 3) + " yr";
  p.series = {series(fd0, render::SeriesStyle::Line, render::palette::grey, "fd  t = 0"),
              series(fd1, render::SeriesStyle::Dashed, render::palette::black, "fd  t = " + t1),
              series(sph0, render::SeriesStyle::Points, render::palette::blue, "sph  t = 0"),
              series(sph1, render::SeriesStyle::Points, render::palette::vermillion, "sph  t = " + t1)};
  p.notes = {"B vs fd at t = " + t1 + ":", error_line(sph1, fd1, params.real("alpha0"))};
  double top = 0.0;
  for (const auto& sr : p.series)
    for (double y : sr.y) top = std::max(top, y);
  p.y.min = 0.0;
  p.y.max = 1.08 * top;
  render::FrameData f;
  f.title = "Fig. 3  (N = " + std::to_string(params.integer("sph_particles")) + ")";
  f.panels = {p};
  return f;
}

RunPictures::RunPictures() = default;
RunPictures::~RunPictures() = default;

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

render::FrameData RunPictures::build(Run& run) {
  Solver& s = run.solver();
  if (const auto* sph_solver = dynamic_cast<const sph::SphSolver*>(&s)) {
    std::vector<std::pair<std::string, Profile>> refs;
    for (Solver* r : run.references()) refs.emplace_back(r->name() + " (reference)", r->profile());
    std::vector<std::string> log;
    for (const auto& e : run.log()) log.push_back(e.text);
    if (log.size() > 8) log.erase(log.begin(), log.end() - 8);
    if (!trails_) trails_ = std::make_unique<ParticleTrails>();
    return sph_frame(*sph_solver, run.params(), run.clock_units(), physical_, refs, run.initial_profile(),
                     run.first_diagnostics(), log, trails_.get());
  }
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
  render::FrameData f = solver_frame(s.name(), run.params(), run.clock_units(), physical_,
                                     run.initial_profile(), now,
                                     s.diagnostics(), run.first_diagnostics(), log, curves);
  // The live error against each reference, over the cloud |z| <= 4.5 z_inf (splash-style L1
  // and the relative integral form).
  size_t at = std::min<size_t>(1, f.hud.size());
  for (size_t i = 0; i < refs.size(); ++i)
    f.hud.insert(f.hud.begin() + long(at++), {"B vs " + run.references()[i]->name(),
                                              error_line(now, refs[i], run.params().real("alpha0"))});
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
  if (n == 3) {  // the paper's run: t = 0 and 5.65e4 yr
    const double t1 = 5.65e4 * si::yr / run.params().tilde_units().time;
    sph::SphSolver sph_solver(run.params());
    const auto fd = make_solver("fd", run.params());
    const Profile s0 = sph_solver.profile(), f0 = fd->profile();
    sph_solver.advance_to(t1);
    fd->advance_to(t1);
    render::Renderer r(1100, 700);
    render::write_png(path, r.render(paper_fig3(s0, sph_solver.profile(), f0, fd->profile(), run.params()),
                                     render::Layout::PaperFig3));
    return;
  }
  throw std::runtime_error("paper_figure: figure " + std::to_string(n) + " is not known; allowed are 1, 2, 3");
}

}  // namespace adl::app
