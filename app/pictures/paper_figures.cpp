#include "app/pictures/paper_figures.hpp"

#include <algorithm>

#include "app/pictures/profile_frames.hpp"
#include "solver/physics/cloud.hpp"
#include "solver/physics/layer.hpp"

namespace adl::app {

using render::Panel;
using render::Series;
using render::SeriesStyle;

const std::vector<double>& paper_fig2_times() {
  static const std::vector<double> times = {0.0, 3.0, 5.0, 10.0, 20.0};
  return times;
}

render::FrameData paper_fig1(const Params& params) {
  const TildeUnits u = params.tilde_units();
  const LayerCase c = params.layer_case();
  const double alpha0 = c.alpha0, z_inf = layer::z_inf_tilde(alpha0);
  const PlotUnits units{true, u};
  const double z_max = 7.0 * z_inf, edge = layer::cloud_edge_tilde(params);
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
    i.x.push_back(x), i.y.push_back(layer::ion_density(rho_si, c.ion_c, c.ion_c_prime));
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
      if (pr.z[k] <= layer::cloud_edge_tilde(params)) {
        s.x.push_back(units.z(pr.z[k]));
        s.y.push_back(units.B(pr.B[k]));
      }
    return s;
  };
  const std::string t1 = short_number(sph1.t_tilde * params.tilde_units().time / si::yr, 3) + " yr";
  // One palette: sph ions in the ions' colour (t = 0 its light tint), fd as neutral lines.
  p.series = {series(fd0, render::SeriesStyle::Line, render::palette::initial, "fd  t = 0"),
              series(fd1, render::SeriesStyle::Dashed, render::palette::reference, "fd  t = " + t1),
              series(sph0, render::SeriesStyle::Points, render::palette::ion_light, "sph  t = 0"),
              series(sph1, render::SeriesStyle::Points, render::palette::ion, "sph  t = " + t1)};
  p.notes = {"B vs fd at t = " + t1 + ":", b_error_line(sph1, fd1, params)};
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

}  // namespace adl::app
