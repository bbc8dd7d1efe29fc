// adlayer fd: quasi-static finite-difference solution (paper Fig. 2; Shu 1983).
#include <cstdio>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/run.hpp"
#include "solver/io/csv.hpp"
#include "solver/io/profile_h5.hpp"

#ifdef ADL_HAVE_RENDER
#include "app/frames.hpp"
#endif

namespace {
using namespace adl;

#ifdef ADL_HAVE_RENDER
// The fd frame: B, rho and v_d now over the initial state, the heads-up facts, the log.
render::FrameData fd_frame(const Params& params, bool physical, const Profile& initial,
                           const Profile& now, const Diagnostics& d, const Diagnostics& first,
                           const std::vector<std::string>& log) {
  const TildeUnits u = params.tilde_units();
  const app::PlotUnits units{physical, u};
  std::vector<app::ProfileCurve> curves = {
      {"fd  t̃ = " + app::short_number(now.t_tilde), &now, render::palette::blue}};
  if (now.t_tilde > 0)
    curves.push_back({"t̃ = 0", &initial, render::palette::grey, render::SeriesStyle::Dashed, 1.5f});
  render::FrameData f;
  f.title = "adlayer fd    t̃ = " + app::short_number(now.t_tilde) + "   (" +
            app::short_number(now.t_tilde * u.time / si::yr) + " yr)";
  f.panels = app::profile_panels(curves, units, params.real("alpha0"));
  f.hud_title = "fd state";
  f.hud = app::hud_lines(now.t_tilde, d, first, params);
  f.log = log;
  return f;
}
#endif

int run_fd(const std::vector<std::string>& args, const std::string& command_line) {
  app::RunOptions o = app::parse_run_options(args);
  if (o.time_specs.empty()) throw app::UsageError("--times T1,T2,... is required");
  if (o.render.frame_every > 0)
    throw app::UsageError("--frame-every: fd draws one frame per output time (--times); "
                          "the step-based option is for sph and grid");
  app::prepare_out_dir(o.out_dir);
  const TildeUnits u = o.params.tilde_units();
  // The factory: with energy_equation on, the fd layer carries the isobaric energy equation.
  const std::unique_ptr<Solver> solver_ptr = app::make_solver("fd", o.params);
  Solver& solver = *solver_ptr;
#ifdef ADL_HAVE_RENDER
  app::PictureOutput pictures(o.render, "fd");
  const Profile initial = solver.profile();
  const Diagnostics first = solver.diagnostics();
#endif
  std::vector<std::string> log;
  io::Table summary{{"t_tilde", "t_yr", "B_c", "rho_c", "flux", "z_half", "steps"}, {}};
  std::vector<Profile> profiles;
  for (double t : o.times()) {
    solver.advance_to(t);
    const Profile p = solver.profile();
    const Diagnostics d = solver.diagnostics();
    io::write_profile_csv(o.out_dir + "/fd_t" + io::time_label(t) + ".csv", p, u);
    summary.rows.push_back({t, t * u.time / si::yr, d.get("B_c"), d.get("rho_c"), d.get("flux"),
                            d.get("z_half"), double(d.steps)});
    char line[512];
    std::snprintf(line, sizeof line,
                  "fd: t~ = %-8g (%.4g yr)  B_c~ = %.6f  rho_c~ = %.6f  flux = %.8f  z_half~ = %.5f"
                  "  steps = %ld",
                  t, t * u.time / si::yr, d.get("B_c"), d.get("rho_c"), d.get("flux"),
                  d.get("z_half"), d.steps);
    std::printf("%s\n", line);
    log.push_back(line);
#ifdef ADL_HAVE_RENDER
    if (pictures.wanted())
      pictures.add(fd_frame(o.params, o.render.physical_units, initial, p, d, first, log));
#endif
    profiles.push_back(p);
  }
  io::write_table_csv(o.out_dir + "/fd_summary.csv", summary);
  io::write_profiles_h5(o.out_dir + "/fd.h5", "fd", profiles, summary, o.params, command_line);
  std::printf("fd: wrote %zu profiles, fd_summary.csv and fd.h5 to %s\n", profiles.size(),
              o.out_dir.c_str());
#ifdef ADL_HAVE_RENDER
  pictures.finish();
#endif
  return 0;
}
}  // namespace

ADL_COMMAND("fd",
            "[--set NAME=VALUE]... --times T1,T2,... --out DIR [--frames DIR] [--png FILE] "
            "[--movie FILE.mp4] [--fps N] [--layout NAME] [--size WxH] [--units tilde|physical]",
            "quasi-static finite-difference solution of eqs. (16)-(19) (paper Fig. 2)", run_fd);
