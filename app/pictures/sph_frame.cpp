#include "app/pictures/sph_frame.hpp"

#include <algorithm>

#include "app/pictures/profile_frames.hpp"
#include "solver/physics/cloud.hpp"
#include "solver/sph/sph_solver.hpp"

namespace adl::app {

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

namespace {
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
  panel_options.cloud_edge_zinf = layer::cloud_edge_zinf(params);
  panel_options.z_max_zinf = panel_options.cloud_edge_zinf + 1.5;  // 6 z_inf by default
  f.panels = profile_panels(curves, units, params.real("alpha0"), panel_options);
  if (auto p = temperature_panel(now, "sph ions", units, f.panels)) f.panels.push_back(*p);
  const double z_scale = units.z(1.0);
  const double z_inf = layer::z_inf_tilde(params.real("alpha0"));
  f.particles.title = "particles";
  f.particles.x.title = units.z_title();
  const double zmax = (layer::cloud_edge_zinf(params) + 1.0) * z_inf * z_scale;
  f.particles.x.min = -zmax, f.particles.x.max = zmax;
  const double edge = layer::cloud_edge_tilde(params) * z_scale;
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
  f.hud = hud_lines(now.t_tilde, d, first, params, u);
  // The live error first, where it cannot be cut off.
  size_t at = std::min<size_t>(1, f.hud.size());
  for (const auto& [name, ref] : references)
    f.hud.insert(f.hud.begin() + long(at++), {"B vs " + name, b_error_line(now, ref, params)});
  f.log = log;
  return f;
}

}  // namespace adl::app
