// adlayer fd: quasi-static finite-difference solution (paper Fig. 2; Shu 1983).
#include <cstdio>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "solver/fd/fd_solver.hpp"
#include "solver/io/csv.hpp"
#include "solver/io/profile_h5.hpp"

namespace {
using namespace adl;

int run_fd(const std::vector<std::string>& args, const std::string& command_line) {
  app::RunOptions o = app::parse_run_options(args);
  if (o.time_specs.empty()) throw app::UsageError("--times T1,T2,... is required");
  app::prepare_out_dir(o.out_dir);
  const TildeUnits u = o.params.tilde_units();
  FdSolver solver(FdConfig::from(o.params));
  io::Table summary{{"t_tilde", "t_yr", "B_c", "rho_c", "flux", "z_half", "steps"}, {}};
  std::vector<Profile> profiles;
  for (double t : o.times()) {
    solver.advance_to(t);
    const Profile p = solver.profile();
    const Diagnostics d = solver.diagnostics();
    io::write_profile_csv(o.out_dir + "/fd_t" + io::time_label(t) + ".csv", p, u);
    summary.rows.push_back({t, t * u.time / si::yr, d.get("B_c"), d.get("rho_c"), d.get("flux"),
                            d.get("z_half"), double(d.steps)});
    std::printf("fd: t~ = %-8g (%.4g yr)  B_c~ = %.6f  rho_c~ = %.6f  flux = %.8f  z_half~ = %.5f"
                "  steps = %ld\n",
                t, t * u.time / si::yr, d.get("B_c"), d.get("rho_c"), d.get("flux"),
                d.get("z_half"), d.steps);
    profiles.push_back(p);
  }
  io::write_table_csv(o.out_dir + "/fd_summary.csv", summary);
  io::write_profiles_h5(o.out_dir + "/fd.h5", "fd", profiles, summary, o.params, command_line);
  std::printf("fd: wrote %zu profiles, fd_summary.csv and fd.h5 to %s\n", profiles.size(),
              o.out_dir.c_str());
  return 0;
}
}  // namespace

ADL_COMMAND("fd", "[--set NAME=VALUE]... --times T1,T2,... --out DIR",
            "quasi-static finite-difference solution of eqs. (16)-(19) (paper Fig. 2)", run_fd);
