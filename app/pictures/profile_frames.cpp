#include "app/pictures/profile_frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/text.hpp"
#include "solver/core/norms.hpp"
#include "solver/physics/cloud.hpp"
#include "solver/physics/layer.hpp"

namespace adl::app {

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
  const double z_inf = layer::z_inf_tilde(alpha0);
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
    if (c.panels & kPanelB) B.series.push_back(curve_series(c, c.profile->B, &PlotUnits::B, units));
    if (c.panels & kPanelRho)
      rho.series.push_back(curve_series(c, c.profile->rho, &PlotUnits::rho, units));
    if (c.panels & kPanelVd) vd.series.push_back(curve_series(c, c.profile->vd, &PlotUnits::vd, units));
  }
  // The end state once the flux has gone: the unmagnetised Spitzer sheet, rho~ = sech^2 z~.
  const ProfileCurve* first_rho = nullptr;
  for (const auto& c : curves)
    if (!first_rho && (c.panels & kPanelRho)) first_rho = &c;
  if (first_rho) {
    const Profile& last = *first_rho->profile;
    Series spitzer;
    spitzer.label = "Spitzer sheet";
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
        for (size_t i = 0; i < c.profile->size() && (c.panels & kPanelRho); ++i)
          if (c.profile->z[i] <= options.z_max_zinf * z_inf && c.profile->rho[i] > 0)
            lo = std::min(lo, c.profile->rho[i]), hi = std::max(hi, c.profile->rho[i]);
      if (hi > 0) rho.y.min = units.rho(std::max(lo, hi * 1e-8) / 2), rho.y.max = units.rho(hi * 2);
    }
    NormWindow window;
    window.z_max = options.cloud_edge_zinf * z_inf;
    const ErrorNorms e = error_norms(last.z, last.rho, last.z, ref, window);
    rho.notes = {"vs Spitzer:", "L_1 = " + markup_number(e.L1), "L_∞ = " + markup_number(e.Linf)};
  }
  return {B, rho, vd};
}

std::vector<render::HudLine> hud_lines(double t_tilde, const Diagnostics& now,
                                       const Diagnostics& first, const Params& params,
                                       const TildeUnits& clock) {
  std::vector<render::HudLine> lines;
  lines.push_back({"t̃", short_number(t_tilde) + "   (" + short_number(t_tilde * clock.time / si::yr) + " yr)"});
  lines.push_back({"steps", std::to_string(now.steps)});
  // The step and what limited it on rows of their own, there from the first frame: rows stay put.
  lines.push_back({"Δt̃", now.dt > 0 ? short_number(now.dt, 3) : "–"});
  lines.push_back({"limited by", render::escape_markup(now.limiter), true});  // a name, as written
  const bool escapes = std::any_of(now.values.begin(), now.values.end(),
                                   [](const auto& v) { return v.first == "flux_escaped"; });
  for (const auto& [name, value] : now.values) {
    if (escapes && (name == "flux_carried" || name == "flux_escaped")) continue;  // the budget
    lines.push_back({render::escape_markup(name), short_number(value, 6)});
    const double v0 = first.get(name);
    if (name == "flux" && escapes) {
      // The budget: flux carried by the ions + flux that left with them (by design); the
      // numerical drift is the flux integral plus the escaped flux against the start.
      const double carried = now.get("flux_carried"), gone = now.get("flux_escaped");
      lines.push_back({"flux budget", short_number(carried, 5) + " carried + " +
                                          short_number(gone, 4) + " escaped", true});
      if (v0 != 0)
        lines.push_back({"flux drift (numerical)",
                         short_number((value + gone - v0 - first.get("flux_escaped")) / std::fabs(v0), 3)});
    } else if ((name == "flux" || name == "mass" || name == "energy") && v0 != 0) {
      lines.push_back({name + " drift", short_number((value - v0) / std::fabs(v0), 3)});
    }
  }
  for (const auto& [name, value] : params.changed())
    lines.push_back({"set " + render::escape_markup(name), render::escape_markup(value)});
  return lines;
}

std::string b_error_line(const Profile& now, const Profile& ref, const Params& params) {
  NormWindow w;
  w.z_max = layer::cloud_edge_tilde(params);
  const ErrorNorms n = error_norms(now.z, now.B, ref.z, ref.B, w);
  return "L_1 " + short_number(n.L1, 3) + "  L_{1,rel} " + short_number(n.L1_rel, 3) + "  L_∞ " +
         short_number(n.Linf, 3);
}

// With the energy equation: the temperature, the isobarically unstable stretches marked
// (Field 1965 criterion evaluated at every point); none without a T_K field.
std::optional<Panel> temperature_panel(const Profile& now, const std::string& label,
                                       const PlotUnits& units, const std::vector<Panel>& panels,
                                       render::Color color) {
  const auto* T = now.field("T_K");
  if (!T || now.size() == 0) return std::nullopt;
  const auto* unstable = now.field("unstable");
  Panel p;
  p.title = "temperature";
  p.x.title = units.z_title();
  p.y.title = "T (K)";
  p.x.min = 0;
  p.x.max = panels.empty() ? units.z(now.z.back()) : panels.front().x.max;
  Series line{label + "  t̃ = " + short_number(now.t_tilde), SeriesStyle::Line, color, 2.0f, {}, {}, {}};
  for (size_t i = 0; i < now.size(); ++i) line.x.push_back(units.z(now.z[i])), line.y.push_back((*T)[i]);
  p.series = {line};
  if (unstable) {
    for (size_t i = 0; i < now.size(); ++i) {
      if ((*unstable)[i] < 0.5) continue;
      const size_t start = i;
      while (i + 1 < now.size() && (*unstable)[i + 1] > 0.5) ++i;
      p.marked.push_back({units.z(now.z[start]), units.z(now.z[i])});
    }
    p.marked_label = "isobarically unstable";  // its own tint: not the grey "out of cloud"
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
      {solver + "  t̃ = " + short_number(now.t_tilde), &now, render::palette::neutral}};
  for (const auto& r : references) curves.push_back(r);
  if (now.t_tilde > 0)
    curves.push_back({"t̃ = 0", &initial, render::palette::initial, render::SeriesStyle::Dashed, 1.5f});
  render::FrameData f;
  f.title = "adlayer " + solver + "    t̃ = " + short_number(now.t_tilde) + "   (" +
            short_number(now.t_tilde * u.time / si::yr) + " yr)";
  ProfilePanels panel_options;
  panel_options.cloud_edge_zinf = layer::cloud_edge_zinf(params);
  f.panels = profile_panels(curves, units, params.real("alpha0"), panel_options);
  f.hud_title = solver + " state";
  f.hud = hud_lines(now.t_tilde, d, first, params, u);
  f.log = log;
  if (auto p = temperature_panel(now, solver, units, f.panels)) f.panels.push_back(*p);
  return f;
}

}  // namespace adl::app
