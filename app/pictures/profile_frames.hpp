#pragma once
// Solver output -> render::FrameData: the only place that knows both the physics
// (profiles in tilde units, unit conversions, the layer's initial state) and the
// renderer's plain arrays and labels. Here the profile panels, the heads-up lines and
// the frame of a profile solver (fd, grid); sph_frame.hpp and paper_figures.hpp build
// on them.
#include <optional>
#include <string>
#include <vector>

#include "render/frame_data.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl::app {

// How the axes are labelled and scaled: tilde units (eq. 15) or AU, kg/m^3, nT, km/s.
struct PlotUnits {
  bool physical = false;
  TildeUnits u;
  double z(double z_tilde) const;
  double rho(double rho_tilde) const;
  double B(double B_tilde) const;
  double vd(double vd_tilde) const;
  std::string z_title() const;
  std::string rho_title() const;
  std::string B_title() const;
  std::string vd_title() const;
};

// One profile drawn as a line (reference solutions) or as points (particle values).
// The panels a curve goes to (bits).
enum ProfilePanel : unsigned { kPanelB = 1, kPanelRho = 2, kPanelVd = 4, kPanelAll = 7 };

struct ProfileCurve {
  std::string label;
  const Profile* profile;
  render::Color color;
  render::SeriesStyle style = render::SeriesStyle::Line;
  float width = 2.0f;
  unsigned panels = kPanelAll;  // ProfilePanel bits
};

struct ProfilePanels {
  double z_max_zinf = 6.0;       // x axis from 0 to this many z_inf (initial scale height)
  double cloud_edge_zinf = 4.5;  // shaded beyond: the run's layer::cloud_edge_zinf (paper: 4.5)
  bool log_rho = true;
};

// Panels B, rho (log by default) and v_d of the curves, against z >= 0.
// The temperature panel of a profile with the energy equation's T_K (unstable stretches
// shaded), or none; its z range follows the first of panels.
std::optional<render::Panel> temperature_panel(const Profile& now, const std::string& label,
                                               const PlotUnits& units,
                                               const std::vector<render::Panel>& panels,
                                               render::Color color = render::palette::blue);
std::vector<render::Panel> profile_panels(const std::vector<ProfileCurve>& curves,
                                          const PlotUnits& units, double alpha0,
                                          const ProfilePanels& options = {});

// Heads-up lines of a solver state: time (t~ and years of the run's clock, `clock`: the
// units of its start, app::Run::clock_units()), steps, dt and its limiter, the diagnostics
// (names as they are, not markup), their drift from the first state, the flux budget where
// flux escapes (carried + escaped, and the numerical drift of the two together), and the
// changed parameters.
std::vector<render::HudLine> hud_lines(double t_tilde, const Diagnostics& now,
                                       const Diagnostics& first, const Params& params,
                                       const TildeUnits& clock);

// The error of B(z) of `now` against `ref` over the cloud |z| <= 4.5 z_inf (splash-style
// L1, the relative integral form and Linf), as one line of markup.
std::string b_error_line(const Profile& now, const Profile& ref, const Params& params);

// The frame of a profile solver (fd, grid): B, rho and v_d now over the initial state
// (dashed), any reference profiles as further lines, the heads-up facts and the log.
// `units` converts t~ to years and the axes to physical units: the units of the solver's
// clock (app::Run::clock_units()), which a mid-run parameter change does not alter.
render::FrameData solver_frame(const std::string& solver, const Params& params,
                               const TildeUnits& units, bool physical,
                               const Profile& initial, const Profile& now, const Diagnostics& d,
                               const Diagnostics& first, const std::vector<std::string>& log,
                               const std::vector<ProfileCurve>& references = {});

// "3.1e-05"-style short numbers for labels.
std::string short_number(double v, int digits = 4);

}  // namespace adl::app
