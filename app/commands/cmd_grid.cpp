// adlayer grid: dynamic Lagrangian grid solution of the equations the SPH solves
// (paper eqs. 10, 12, 13 with neutral inertia; solver/grid, docs/grid.md).
#include <cstdio>

#include "app/commands/commands.hpp"
#include "app/commands/profile_command.hpp"
#include "solver/grid/grid_solver.hpp"

namespace {
using namespace adl;

std::string banner(const Params& p) {
  const GridConfig cfg = GridConfig::from(p);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%d nodes, edge %s, t_dyn/t_amb = %.5g, viscosity %g (+ linear %g), drift %s",
                cfg.points, p.choice("grid_edge").c_str(), cfg.time_ratio, cfg.viscosity,
                cfg.viscosity_linear, cfg.drift ? "on" : "off");
  return buf;
}

int run_grid(const std::vector<std::string>& args, const std::string& command_line) {
  return app::run_profile_command(
      {"grid",
       {"B_c", "rho_c", "flux", "z_half", "z_edge", "energy", "kinetic_energy", "v_max",
        "newton_iterations"},
       banner},
      args, command_line);
}
}  // namespace

ADL_COMMAND("grid",
            "[--set NAME=VALUE]... --times T1,T2,... --out DIR [--frames DIR] [--png FILE] "
            "[--movie FILE.mp4] [--fps N] [--layout NAME] [--size WxH] [--units tilde|physical]",
            "dynamic grid solution (neutral inertia kept) of eqs. (10), (12), (13)", run_grid);
