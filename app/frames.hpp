#pragma once
// Solver output -> render::FrameData: the only place that knows both the physics
// (profiles in tilde units, unit conversions, the layer's initial state) and the
// renderer's plain arrays and labels.
#include <optional>
#include <string>
#include <vector>

#include <memory>

#include "app/cli.hpp"
#include "render/frame.hpp"
#include "render/frame_data.hpp"
#include "render/output.hpp"
#include "solver/params.hpp"
#include "solver/solver.hpp"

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
struct ProfileCurve {
  std::string label;
  const Profile* profile;
  render::Color color;
  render::SeriesStyle style = render::SeriesStyle::Line;
  float width = 2.0f;
};

struct ProfilePanels {
  double z_max_zinf = 6.0;       // x axis from 0 to this many z_inf (initial scale height)
  double cloud_edge_zinf = 4.5;  // shaded beyond (the paper's cloud extent, Fig. 1)
  bool log_rho = true;
};

// Panels B, rho (log by default) and v_d of the curves, against z >= 0.
// The temperature panel of a profile with the energy equation's T_K (unstable stretches
// shaded), or none; its z range follows the first of panels.
std::optional<render::Panel> temperature_panel(const Profile& now, const std::string& label,
                                               const PlotUnits& units,
                                               const std::vector<render::Panel>& panels);
std::vector<render::Panel> profile_panels(const std::vector<ProfileCurve>& curves,
                                          const PlotUnits& units, double alpha0,
                                          const ProfilePanels& options = {});

// Heads-up lines of a solver state: time (t~ and years), steps, dt and its limiter,
// the diagnostics, their drift from the first state, and the changed parameters.
std::vector<render::HudLine> hud_lines(double t_tilde, const Diagnostics& now,
                                       const Diagnostics& first, const Params& params);

// The frame of a profile solver (fd, grid): B, rho and v_d now over the initial state
// (dashed), any reference profiles as further lines, the heads-up facts and the log.
// `units` converts t~ to years and the axes to physical units: the units of the solver's
// clock (app::Run::clock_units()), which a mid-run parameter change does not alter.
render::FrameData solver_frame(const std::string& solver, const Params& params,
                               const TildeUnits& units, bool physical,
                               const Profile& initial, const Profile& now, const Diagnostics& d,
                               const Diagnostics& first, const std::vector<std::string>& log,
                               const std::vector<ProfileCurve>& references = {});

// Paper Fig. 1: the initial neutral density, ion density and drift velocity, cloud and
// out-of-cloud medium (shaded beyond 4.5 z_inf), in AU, kg/m^3 and km/s.
render::FrameData paper_fig1(const Params& params);
// Paper Fig. 2: (a) v~_d and (b) rho~ against z~ at the given times (tilde units).
render::FrameData paper_fig2(const std::vector<Profile>& profiles);

// Short trails for a row of the particle strip: remembers the last positions of every
// particle (same order each frame) and hands them to the flagged ones (by default bared
// and escaped ions), so their escape can be watched.
class ParticleTrails {
 public:
  explicit ParticleTrails(size_t length = 8,
                          uint8_t flagged = render::kParticleBared | render::kParticleEscaped);
  // Records row.z and sets row.trails: earlier positions, oldest first, for flagged
  // particles; empty for the others. A change in the particle count starts afresh.
  void update(render::ParticleRow& row);

 private:
  size_t length_;
  uint8_t flagged_;
  std::vector<std::vector<double>> history_;  // per particle, oldest first
};

// The picture outputs of a run command (--frames, --png, --movie; see RenderOptions):
// construct once, add() a frame per output time (or every K steps), finish() at the
// end. A missing or failing ffmpeg is a message on stderr and the run goes on.
class PictureOutput {
 public:
  PictureOutput(const RenderOptions& options, std::string command);
  bool wanted() const { return bool(renderer_); }
  void add(const render::FrameData& frame);
  // Writes --png, waits for the PNG sequence, closes the movie; prints what it wrote.
  void finish();

 private:
  RenderOptions options_;
  std::string command_;
  render::Layout layout_ = render::Layout::Profiles;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::PngSequence> frames_;
  std::unique_ptr<render::MovieWriter> movie_;
  render::Image last_;
};

// "3.1e-05"-style short numbers for labels.
std::string short_number(double v, int digits = 4);

}  // namespace adl::app
