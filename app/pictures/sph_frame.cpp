#include "app/pictures/sph_frame.hpp"

#include <algorithm>
#include <cmath>

#include "app/pictures/profile_frames.hpp"
#include "solver/physics/cloud.hpp"
#include "solver/sph/sph_solver.hpp"

namespace adl::app {

namespace {

using render::palette::ion;

render::ParticleRow neutral_row(const sph::ParticleTable& t, double z_scale) {
  render::ParticleRow row;
  row.label = "neutrals";
  row.color = render::palette::neutral;
  for (size_t k = 0; k < t.z.size(); ++k) {
    row.z.push_back(t.z[k] * z_scale);
    row.flags.push_back(t.flag[k] == int(sph::Flag::Boundary) ? render::kParticleBoundary : 0);
    row.ids.push_back(t.id[k]);
  }
  return row;
}

// The cloud neutrals at z >= 0 as a profile (their own density, not the ions' view of it).
Profile neutral_profile(const sph::ParticleTable& t, double t_tilde) {
  std::vector<std::pair<double, double>> zr;
  for (size_t k = 0; k < t.z.size(); ++k)
    if (t.flag[k] == int(sph::Flag::Cloud) && t.z[k] >= 0) zr.push_back({t.z[k], t.rho[k]});
  std::sort(zr.begin(), zr.end());
  Profile p;
  p.t_tilde = t_tilde;
  for (const auto& [z, r] : zr) p.z.push_back(z), p.rho.push_back(r), p.B.push_back(0), p.vd.push_back(0);
  return p;
}

// A cumulative step line of one side's escapes (count or flux) against t~.
render::Series cumulative(const std::vector<sph::BaredEvent>& events, bool left, bool flux,
                          double t_now, const std::string& label, render::SeriesStyle style) {
  render::Series s;
  s.label = label;
  s.style = style;
  s.color = ion;
  s.width = 2.0f;
  double total = 0;
  s.x.push_back(0), s.y.push_back(0);
  for (const auto& e : events) {
    if ((e.z_tilde < 0) != left) continue;
    s.x.push_back(e.t_tilde), s.y.push_back(total);
    total += flux ? e.flux_tilde : 1.0;
    s.x.push_back(e.t_tilde), s.y.push_back(total);
  }
  s.x.push_back(t_now), s.y.push_back(total);
  return s;
}

}  // namespace

std::vector<render::Panel> escape_history_panels(const std::vector<sph::BaredEvent>& events,
                                                 double t_now, double flux_total, long followed) {
  const double t_max = std::max(t_now, 1e-3);
  std::vector<render::Panel> panels(2);
  const char* titles[] = {"ions escaped", "flux escaped"};
  const char* y_titles[] = {"count", "Φ̃ (B̃ z̃)"};
  for (int k = 0; k < 2; ++k) {
    render::Panel& p = panels[k];
    p.title = titles[k];
    p.x.title = "t̃";
    p.y.title = y_titles[k];
    p.x.min = 0, p.x.max = t_max;
    p.y.min = 0;
    p.legend = render::Corner::TopLeft;
    // The sides of a symmetric layer overlap: the z < 0 side dashed in black over the other.
    p.series = {cumulative(events, false, k == 1, t_now, "z > 0 side", render::SeriesStyle::Line),
                cumulative(events, true, k == 1, t_now, "z < 0 side", render::SeriesStyle::Dashed)};
    p.series[0].width = 3.5f;
    p.series[1].color = render::palette::black;
    p.series[1].width = 1.5f;
    double top = 0;
    for (const auto& s : p.series) top = std::max(top, s.y.back());
    p.y.max = std::max(k == 0 ? 4.0 : 1e-3, 1.15 * top);
  }
  const EscapeBooks b = escape_books(events);
  if (flux_total > 0)
    panels[1].notes = {short_number(100 * (b.flux_left + b.flux_right) / flux_total, 3) +
                       " % of the flux"};
  // The followed ion's escape: a ringed point on each history line.
  for (const auto& e : events) {
    if (e.id != followed) continue;
    const auto books = escape_books({events.begin(), events.begin() + (&e - events.data()) + 1});
    const bool left = e.z_tilde < 0;
    const double at[] = {double(left ? books.left : books.right), left ? books.flux_left : books.flux_right};
    for (int k = 0; k < 2; ++k) {
      render::Series s;
      s.style = render::SeriesStyle::Points;
      s.color = render::palette::ion_escaped;
      s.width = 4.0f;
      s.x = {e.t_tilde};
      s.y = {at[k]};
      s.flags = {render::kPointHighlight};
      s.label = "ion " + std::to_string(followed);
      panels[k].series.push_back(s);
    }
  }
  return panels;
}

render::FrameData sph_frame(const sph::SphSolver& s, const Params& params, const TildeUnits& u,
                            bool physical,
                            const std::vector<std::pair<std::string, Profile>>& references,
                            const Profile& initial, const Diagnostics& first,
                            const std::vector<std::string>& log, IonTracker* tracker) {
  if (tracker) tracker->sample(s);
  const Profile now = s.profile();
  const Diagnostics d = s.diagnostics();
  const PlotUnits units{physical, u};
  const sph::ParticleTable neutrals = s.neutral_table();
  const Profile neutral_now = neutral_profile(neutrals, now.t_tilde);
  // The time is in the frame's title; the legend names what each mark is.
  std::vector<ProfileCurve> curves = {
      {"sph ions", &now, ion, render::SeriesStyle::Points, 2.5f, kPanelB | kPanelVd},
      {"sph neutrals", &neutral_now, render::palette::neutral, render::SeriesStyle::Points,
       2.5f, kPanelRho}};
  for (size_t i = 0; i < references.size(); ++i)
    curves.push_back({references[i].first, &references[i].second,
                      render::palette::reference_shade(i), render::SeriesStyle::Line, 1.5f});
  if (now.t_tilde > 0)
    curves.push_back({"t̃ = 0", &initial, render::palette::initial, render::SeriesStyle::Dashed, 1.2f});
  render::FrameData f;
  f.title = "adlayer sph    t̃ = " + short_number(now.t_tilde) + "   (" +
            short_number(now.t_tilde * u.time / si::yr) + " yr)   N = " +
            std::to_string(params.integer("sph_particles"));
  ProfilePanels panel_options;  // "out of cloud" beyond the run's own cloud edge
  panel_options.cloud_edge_zinf = layer::cloud_edge_zinf(params);
  panel_options.z_max_zinf = panel_options.cloud_edge_zinf + 1.5;  // 6 z_inf by default
  f.panels = profile_panels(curves, units, params.real("alpha0"), panel_options);
  if (auto p = temperature_panel(now, "sph gas", units, f.panels, render::palette::neutral))
    f.panels.push_back(*p);
  const double z_scale = units.z(1.0);
  const double z_inf = layer::z_inf_tilde(params.real("alpha0"));
  f.particles.title = "particles";
  f.particles.x.title = units.z_title();
  const double zmax_tilde = (layer::cloud_edge_zinf(params) + 1.0) * z_inf;
  const double zmax = zmax_tilde * z_scale;
  f.particles.x.min = -zmax, f.particles.x.max = zmax;
  const double edge = layer::cloud_edge_tilde(params) * z_scale;
  f.particles.shaded = {{-zmax, -edge}, {edge, zmax}};
  IonTracker untracked(1);
  IonTracker& t = tracker ? *tracker : untracked;
  render::ParticleRow ions = t.ion_row(s, zmax_tilde, z_scale);
  if (!tracker) ions.trails.clear();
  f.particles.rows = {ions, neutral_row(neutrals, z_scale)};
  const bool escaping = s.config().edge_ions_escape;
  if (escaping) {
    const EscapeBooks b = escape_books(s.bared_events());
    f.particles.note_left = "← " + std::to_string(b.left) + " escaped";
    f.particles.note_right = std::to_string(b.right) + " escaped →";
    const double total = d.get("flux_carried") + d.get("flux_escaped");
    for (auto& p : escape_history_panels(s.bared_events(), now.t_tilde, total, t.followed()))
      f.panels.push_back(p);
  }
  // The followed ion, ringed on the profile panels (at |z|: they show z >= 0).
  if (t.followed() >= 0) {
    f.particles.followed_label = "ion " + std::to_string(t.followed());
    const sph::ParticleTable it = s.ion_table();
    for (size_t k = 0; k < it.id.size(); ++k) {
      if (it.id[k] != t.followed()) continue;
      const double z = units.z(std::fabs(it.z[k]));
      const double side = it.z[k] < 0 ? -1.0 : 1.0;  // B and rho are even in z, v_d odd
      const double ys[] = {units.B(it.B[k]), units.rho(it.rho[k]), units.vd(side * it.vd[k])};
      for (int p = 0; p < 3; ++p) {
        render::Series mark;
        mark.label = "ion " + std::to_string(t.followed());
        mark.style = render::SeriesStyle::Points;
        mark.color = p == 1 ? render::palette::neutral : ion;
        mark.width = 4.0f;
        mark.x = {z};
        mark.y = {ys[p]};
        mark.flags = {render::kPointHighlight};
        f.panels[p].series.push_back(mark);
      }
    }
  }
  f.hud_title = "sph state";
  f.hud = hud_lines(now.t_tilde, d, first, params, u);
  // The live error first, where it cannot be cut off.
  size_t line = std::min<size_t>(1, f.hud.size());
  for (const auto& [name, ref] : references)
    f.hud.insert(f.hud.begin() + long(line++), {"B vs " + name, b_error_line(now, ref, params), true});
  f.log = log;
  return f;
}

}  // namespace adl::app
