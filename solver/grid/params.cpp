// Parameters of the grid solver: this module's section of the one parameter table.
#include "solver/grid/grid_solver.hpp"
#include "solver/core/params.hpp"

namespace adl {

std::vector<ParamSpec> grid_param_specs() {
  using K = ParamKind;
  return {
      // --- dynamic Lagrangian grid (eqs. 10, 12, 13 with inertia; solver/grid) ----------
      {"grid_points", "1", K::Integer, 2000, 16, 200000,
       "grid nodes of the dynamic grid solver from the mid-plane to the outer edge", "grid"},
      choice_spec<GridEdge>(
          "grid_edge", GridEdge::Surface,
          {{GridEdge::Surface, "surface"}, {GridEdge::Truncated, "truncated"}, {GridEdge::Closed, "closed"}},
          "outer edge of the dynamic grid: surface = full layer to sigma~ = 1 with zero total "
          "pressure; truncated = cut at grid_edge_zinf with the initial rho, B and total pressure "
          "held (flux leaves through it); closed = the same cut as a free surface held by the "
          "envelope's weight 1 - sigma~^2 with no flux through it (dB/dsigma = 0: the envelope "
          "expands)",
          "grid"),
      {"grid_zmax", "z_inf", K::Real, 11.0, 4.0, 30.0,
       "outermost node (initial z / z_inf) of the surface edge; the last cell reaches sigma~ = 1",
       "grid"},
      {"grid_edge_zinf", "z_inf", K::Real, 4.5, 0.5, 30.0,
       "truncated and closed edges: initial z / z_inf of the mass coordinate where the layer is cut", "grid"},
      ParamSpec{"grid_dt_max", "t~", K::Real, 0.005, 1e-6, 1.0,
                "largest time step of the dynamic grid solver (BDF2), in tilde time units", "grid"}
          .mid_run_in({"grid"}),
      ParamSpec{"grid_viscosity", "1", K::Real, 1.0, 0.0, 10.0,
                "quadratic artificial viscosity Q = c rho dv^2 in compression (von "
                "Neumann-Richtmyer; second order where the flow is smooth); 0 = off",
                "grid"}
          .mid_run_in({"grid"}),
      ParamSpec{"grid_viscosity_linear", "1", K::Real, 0.0, 0.0, 10.0,
                "linear artificial bulk viscosity Q = -c rho a dv (first order in the cell "
                "width); 0 = off",
                "grid"}
          .mid_run_in({"grid"}),
      ParamSpec{"grid_drift", "1", K::Boolean, 1, 0, 1,
                "ambipolar drift on (true) or off (false: flux frozen into the neutrals)", "grid"}
          .mid_run_in({"grid"}),
      ParamSpec{"grid_time_ratio_scale", "1", K::Real, 1.0, 1e-4, 100.0,
                "multiplies the ratio of the dynamical to the ambipolar time unit (0 -> "
                "quasi-static)",
                "grid"}
          .mid_run_in({"grid"}),
  };
}

}  // namespace adl
