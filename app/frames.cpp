#include "app/frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solver/norms.hpp"
#include "solver/physics/layer.hpp"

namespace adl::app {

using render::Color;
using render::Panel;
using render::Series;
using render::SeriesStyle;

double PlotUnits::z(double v) const { return physical ? v * u.length / si::AU : v; }
double PlotUnits::rho(double v) const { return physical ? v * u.density : v; }
double PlotUnits::B(double v) const { return physical ? v * u.B * 1e9 : v; }
double PlotUnits::vd(double v) const { return physical ? v * u.vd / 1e3 : v; }
std::string PlotUnits::z_title() const { return physical ? "z (AU)" : "z̃"; }
std::string PlotUnits::rho_title() const { return physical ? "ρ (kg/m^3)" : "ρ̃"; }
std::string PlotUnits::B_title() const { return physical ? "B (nT)" : "B̃"; }
std::string PlotUnits::vd_title() const { return physical ? "v_d (km/s)" : "ṽ_d"; }

std::string short_number(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

namespace {

// "2.31×10^{-3}" (markup for the renderer); plain below 1e4 and above 1e-2.
std::string markup_number(double v) {
  if (v == 0 || (std::fabs(v) >= 1e-2 && std::fabs(v) < 1e4)) return short_number(v, 3);
  const int e = int(std::floor(std::log10(std::fabs(v))));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f×10^{%d}", v / std::pow(10.0, e), e);
  return buf;
}

Series curve_series(const ProfileCurve& c, const std::vector<double>& values,
                    double (PlotUnits::*convert)(double) const, const PlotUnits& units) {
  Series s;
  s.label = c.label;
  s.style = c.style;
  s.color = c.color;
  s.width = c.width;
  const Profile& p = *c.profile;
  for (size_t i = 0; i < p.size() && i < values.size(); ++i) {
    s.x.push_back(units.z(p.z[i]));
    s.y.push_back((units.*convert)(values[i]));
  }
  return s;
}

Panel empty_panel(const PlotUnits& units, const std::string& y_title, double z_max, double edge) {
  Panel p;
  p.x.title = units.z_title();
  p.y.title = y_title;
  p.x.min = 0;
  p.x.max = z_max;
  p.shaded = {{edge, z_max}};
  p.shaded_label = "out of cloud";
  return p;
}

}  // namespace

std::vector<Panel> profile_panels(const std::vector<ProfileCurve>& curves, const PlotUnits& units,
                                  double alpha0, const ProfilePanels& options) {
  const double z_inf = 1.0 + alpha0;  // tilde units
  const double z_max = units.z(options.z_max_zinf * z_inf);
  const double edge = units.z(options.cloud_edge_zinf * z_inf);
  Panel B = empty_panel(units, units.B_title(), z_max, edge);
  Panel rho = empty_panel(units, units.rho_title(), z_max, edge);
  Panel vd = empty_panel(units, units.vd_title(), z_max, edge);
  B.title = "magnetic field";
  rho.title = "neutral density";
  vd.title = "drift velocity";
  rho.y.log = options.log_rho;
  if (options.log_rho) rho.legend = render::Corner::BottomLeft;
  rho.notes_corner = render::Corner::TopRight;
  vd.legend = render::Corner::TopLeft;
  rho.shaded_label = vd.shaded_label = "";  // one legend entry for the bands is enough
  for (const auto& c : curves) {
    B.series.push_back(curve_series(c, c.profile->B, &PlotUnits::B, units));
    rho.series.push_back(curve_series(c, c.profile->rho, &PlotUnits::rho, units));
    vd.series.push_back(curve_series(c, c.profile->vd, &PlotUnits::vd, units));
  }
  // The end state once the flux has gone: the unmagnetised Spitzer sheet, rho~ = sech^2 z~.
  if (!curves.empty()) {
    const Profile& last = *curves.front().profile;
    Series spitzer;
    spitzer.label = units.physical ? "Spitzer sheet" : "Spitzer sech^2 z̃";
    spitzer.style = SeriesStyle::Dashed;
    spitzer.color = render::palette::black;
    spitzer.width = 1.3f;
    std::vector<double> ref;
    for (int i = 0; i <= 400; ++i) {
      const double z = options.z_max_zinf * z_inf * i / 400.0;
      spitzer.x.push_back(units.z(z));
      spitzer.y.push_back(units.rho(layer::spitzer_rho(z)));
    }
    for (double z : last.z) ref.push_back(layer::spitzer_rho(z));
    rho.series.push_back(spitzer);
    // The log axis spans the solver's curves (the Spitzer line falls much further).
    if (options.log_rho) {
      double lo = INFINITY, hi = 0;
      for (const auto& c : curves)
        for (size_t i = 0; i < c.profile->size(); ++i)
          if (c.profile->z[i] <= options.z_max_zinf * z_inf && c.profile->rho[i] > 0)
            lo = std::min(lo, c.profile->rho[i]), hi = std::max(hi, c.profile->rho[i]);
      if (hi > 0) rho.y.min = units.rho(std::max(lo, hi * 1e-8) / 2), rho.y.max = units.rho(hi * 2);
    }
    NormWindow window;
    window.z_max = options.cloud_edge_zinf * z_inf;
    const ErrorNorms e = error_norms(last.z, last.rho, last.z, ref, window);
    rho.notes = {"vs Spitzer sheet", "L_1 = " + markup_number(e.L1), "L_∞ = " + markup_number(e.Linf)};
  }
  return {B, rho, vd};
}

std::vector<render::HudLine> hud_lines(double t_tilde, const Diagnostics& now,
                                       const Diagnostics& first, const Params& params) {
  const TildeUnits u = params.tilde_units();
  std::vector<render::HudLine> lines;
  lines.push_back({"t̃", short_number(t_tilde) + "   (" + short_number(t_tilde * u.time / si::yr) + " yr)"});
  lines.push_back({"steps", std::to_string(now.steps)});
  if (now.dt > 0)
    lines.push_back({"Δt̃", short_number(now.dt, 3) + "   (" + now.limiter + ")"});
  for (const auto& [name, value] : now.values) {
    lines.push_back({name, short_number(value, 6)});
    const double v0 = first.get(name);
    if ((name == "flux" || name == "mass" || name == "energy") && v0 != 0)
      lines.push_back({name + " drift", short_number((value - v0) / std::fabs(v0), 3)});
  }
  for (const auto& [name, value] : params.changed()) lines.push_back({"set " + name, value});
  return lines;
}

// With the energy equation: the temperature, the isobarically unstable stretches shaded
// (Field 1965 criterion evaluated at every point); none without a T_K field.
std::optional<Panel> temperature_panel(const Profile& now, const std::string& label,
                                       const PlotUnits& units, const std::vector<Panel>& panels) {
  const auto* T = now.field("T_K");
  if (!T || now.size() == 0) return std::nullopt;
  const auto* unstable = now.field("unstable");
  Panel p;
  p.title = "temperature";
  p.x.title = units.z_title();
  p.y.title = "T (K)";
  p.x.min = 0;
  p.x.max = panels.empty() ? units.z(now.z.back()) : panels.front().x.max;
  Series line{label + "  t̃ = " + short_number(now.t_tilde), SeriesStyle::Line,
              render::palette::vermillion, 2.0f, {}, {}, {}};
  for (size_t i = 0; i < now.size(); ++i) line.x.push_back(units.z(now.z[i])), line.y.push_back((*T)[i]);
  p.series = {line};
  if (unstable) {
    for (size_t i = 0; i < now.size(); ++i) {
      if ((*unstable)[i] < 0.5) continue;
      const size_t start = i;
      while (i + 1 < now.size() && (*unstable)[i + 1] > 0.5) ++i;
      p.shaded.push_back({units.z(now.z[start]), units.z(now.z[i])});
    }
    p.shaded_label = "isobarically unstable";
  }
  return p;
}

render::FrameData solver_frame(const std::string& solver, const Params& params,
                               const TildeUnits& u, bool physical,
                               const Profile& initial, const Profile& now, const Diagnostics& d,
                               const Diagnostics& first, const std::vector<std::string>& log,
                               const std::vector<ProfileCurve>& references) {
  const PlotUnits units{physical, u};
  std::vector<ProfileCurve> curves = {
      {solver + "  t̃ = " + short_number(now.t_tilde), &now, render::palette::blue}};
  for (const auto& r : references) curves.push_back(r);
  if (now.t_tilde > 0)
    curves.push_back({"t̃ = 0", &initial, render::palette::grey, render::SeriesStyle::Dashed, 1.5f});
  render::FrameData f;
  f.title = "adlayer " + solver + "    t̃ = " + short_number(now.t_tilde) + "   (" +
            short_number(now.t_tilde * u.time / si::yr) + " yr)";
  f.panels = profile_panels(curves, units, params.real("alpha0"));
  f.hud_title = solver + " state";
  f.hud = hud_lines(now.t_tilde, d, first, params);
  f.log = log;
  if (auto p = temperature_panel(now, solver, units, f.panels)) f.panels.push_back(*p);
  return f;
}

render::FrameData paper_fig1(const Params& params) {
  const TildeUnits u = params.tilde_units();
  const LayerCase c = params.layer_case();
  const double alpha0 = c.alpha0, z_inf = 1.0 + alpha0;
  const PlotUnits units{true, u};
  const double z_max = 7.0 * z_inf, edge = 4.5 * z_inf;
  auto panel = [&](const std::string& title, const std::string& y_title, bool log) {
    Panel p;
    p.title = title;
    p.y.title = y_title;
    p.y.log = log;
    p.x.min = units.z(-z_max);
    p.x.max = units.z(z_max);
    p.shaded = {{units.z(-z_max), units.z(-edge)}, {units.z(edge), units.z(z_max)}};
    return p;
  };
  Panel neutral = panel("neutral density", "ρ (kg/m^3)", true);
  Panel ion = panel("ion density", "ρ_i (kg/m^3)", true);
  Panel drift = panel("drift velocity", "v_d (km/s)", false);
  neutral.shaded_label = "out-of-cloud medium";
  neutral.legend = render::Corner::TopRight;
  drift.x.title = units.z_title();
  Series n{"", SeriesStyle::Line, render::palette::blue, 2.0f, {}, {}, {}};
  Series i = n, d = n;
  i.color = render::palette::vermillion;
  d.color = render::palette::green;
  const int points = 1401;
  for (int k = 0; k < points; ++k) {
    const double z = -z_max + 2 * z_max * k / (points - 1);
    const double rho_si = layer::initial_rho(z, alpha0) * u.density;
    const double x = units.z(z);
    n.x.push_back(x), n.y.push_back(rho_si);
    i.x.push_back(x), i.y.push_back(ion_density_si(rho_si, c.ion_c, c.ion_c_prime));
    d.x.push_back(x), d.y.push_back(units.vd(layer::initial_vd(z, alpha0, u.eps_tilde)));
  }
  neutral.series = {n};
  ion.series = {i};
  drift.series = {d};
  render::FrameData f;
  f.panels = {neutral, ion, drift};
  return f;
}

render::FrameData paper_fig2(const std::vector<Profile>& profiles) {
  Panel a, b;
  a.title = "(a)   drift velocity";
  b.title = "(b)   neutral density";
  a.x.title = b.x.title = "z̃";
  a.y.title = "ṽ_d";
  b.y.title = "ρ̃";
  a.x.min = b.x.min = 0;
  a.x.max = 12;
  b.x.max = 8;
  a.y.min = b.y.min = 0;
  b.y.max = 1.0;
  a.legend = render::Corner::TopLeft;
  for (size_t k = 0; k < profiles.size(); ++k) {
    const Profile& p = profiles[k];
    Series s;
    s.label = "t̃ = " + short_number(p.t_tilde);
    s.color = render::palette::cycle(k);
    s.width = 2.0f;
    s.x = p.z;
    Series r = s;
    s.y = p.vd;
    r.y = p.rho;
    a.series.push_back(s);
    b.series.push_back(r);
  }
  render::FrameData f;
  f.panels = {a, b};
  return f;
}

ParticleTrails::ParticleTrails(size_t length, uint8_t flagged)
    : length_(std::max<size_t>(1, length)), flagged_(flagged) {}

void ParticleTrails::update(render::ParticleRow& row) {
  if (history_.size() != row.z.size()) history_.assign(row.z.size(), {});
  row.trails.assign(row.z.size(), {});
  for (size_t i = 0; i < row.z.size(); ++i) {
    std::vector<double>& h = history_[i];
    const uint8_t flags = i < row.flags.size() ? row.flags[i] : 0;
    if (flags & flagged_) row.trails[i] = h;  // the positions before this frame
    h.push_back(row.z[i]);
    if (h.size() > length_) h.erase(h.begin());
  }
}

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
      std::fprintf(stderr, "adlayer %s: %s\n", name, e.what());
    }
    movie_.reset();
  }
}

}  // namespace adl::app
