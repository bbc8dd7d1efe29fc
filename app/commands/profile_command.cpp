#include "app/commands/profile_command.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "app/cli.hpp"
#include "app/pictures/picture_output.hpp"
#include "app/pictures/profile_frames.hpp"
#include "app/session/progress.hpp"
#include "app/session/run.hpp"
#include "solver/io/csv.hpp"
#include "solver/io/profile_h5.hpp"
#include "solver/io/xdmf.hpp"

namespace adl::app {

namespace {
int run_profile_command(const ProfileCommand& c, RunOptions& o, const std::string& command_line) {
  finish_run_options(o);
  if (o.time_specs.empty()) throw UsageError("--times T1,T2,... is required");
  if (o.render.frame_every > 0)
    throw UsageError("--frame-every: " + c.solver + " draws its frames evenly spaced in t~ "
                     "(--frame-dt or --frame-count); the step-based option is for sph");
  if (o.render.follow_ion >= 0)
    throw UsageError("--follow: " + c.solver + " has no particles; ions are followed in sph");
  prepare_out_dir(o.out_dir);
  const TildeUnits u = o.params.tilde_units();
  const std::unique_ptr<Solver> solver = make_solver(c.solver, o.params);
  if (c.banner) std::printf("%s: %s\n", c.solver.c_str(), c.banner(o.params).c_str());
  solver->check_reachable(o.times().back());  // beyond the step budget: refused before a step
  const Profile initial = solver->profile();
  const Diagnostics first = solver->diagnostics();
  PictureOutput pictures(o.render, c.solver, solver->time(), o.times().back(), u.time / si::yr);
  std::vector<std::string> log;
  auto frame = [&] {
    return solver_frame(c.solver, o.params, u, o.render.physical_units, initial, solver->profile(),
                        solver->diagnostics(), first, log);
  };
  auto advance = [&](double t) { solver->advance_to(t); };
  io::Table summary{{"t_tilde", "t_yr"}, {}};
  for (const auto& k : c.summary_keys) summary.columns.push_back(k);
  summary.columns.insert(summary.columns.end(), {"steps", "wall_s"});
  std::vector<Profile> profiles;
  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar(o.quiet, o.warn_wall);
  bar.start(solver->time(), o.times().back(), c.solver);
  solver->set_progress_hook([&bar](double now) { bar.update(now); });
  for (double t : o.times()) {
    pictures.advance_to(t, advance, frame);  // through the frame times before t
    bar.finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Profile p = solver->profile();
    const Diagnostics d = solver->diagnostics();
    io::write_profile_csv(o.out_dir + "/" + c.solver + "_t" + io::time_label(t) + ".csv", p, u);
    std::vector<double> row = {t, t * u.time / si::yr};
    char line[512];
    int len = std::snprintf(line, sizeof line, "%s: t~ = %-8g (%.4g yr)", c.solver.c_str(), t,
                            t * u.time / si::yr);
    for (const auto& k : c.summary_keys) {
      row.push_back(d.get(k));
      if (len < int(sizeof line))
        len += std::snprintf(line + len, sizeof line - size_t(len), "  %s = %.6g", k.c_str(), d.get(k));
    }
    row.push_back(double(d.steps));
    row.push_back(wall);
    summary.rows.push_back(row);
    if (len < int(sizeof line))
      std::snprintf(line + len, sizeof line - size_t(len), "  steps = %ld  wall = %.2f s", d.steps, wall);
    std::printf("%s\n", line);
    log.push_back(line);
    profiles.push_back(p);
  }
  solver->set_progress_hook(nullptr);
  io::write_table_csv(o.out_dir + "/" + c.solver + "_summary.csv", summary);
  io::write_profiles_h5(o.out_dir + "/" + c.solver + ".h5", c.solver, profiles, summary, o.params,
                        command_line);
  io::write_xdmf_sidecar(o.out_dir + "/" + c.solver + ".h5");  // for ParaView/VisIt
  std::printf("%s: wrote %zu profiles, %s_summary.csv, %s.h5 and %s.xmf to %s\n", c.solver.c_str(),
              profiles.size(), c.solver.c_str(), c.solver.c_str(), c.solver.c_str(), o.out_dir.c_str());
  pictures.finish(frame);
  return 0;
}
}  // namespace

Runner define_profile_command(CLI::App& app, const ProfileCommand& c) {
  auto o = std::make_shared<RunOptions>();
  add_run_options(app, *o);
  return [c, o](const std::string& command_line) { return run_profile_command(c, *o, command_line); };
}

}  // namespace adl::app
