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

app::Runner define_grid(CLI::App& app) {
  return app::define_profile_command(
      app, {"grid",
            {"B_c", "rho_c", "flux", "z_half", "z_edge", "energy", "kinetic_energy", "v_max",
             "newton_iterations"},
            banner});
}
}  // namespace

ADL_COMMAND("grid", "--times T1,T2,... --out DIR [--set NAME=VALUE]... [picture options]",
            "dynamic grid solution (neutral inertia kept) of eqs. (10), (12), (13)",
            "  adlayer grid --times 0,1,2 --out out/grid\n"
            "  adlayer grid --times 1 --set grid_points=800 --out out/g800 --png out/g800/last.png\n",
            define_grid);
