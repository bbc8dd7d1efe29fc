// Parameters of the fd solver: this module's section of the one parameter table.
#include "solver/core/params.hpp"

namespace adl {

std::vector<ParamSpec> fd_param_specs() {
  using K = ParamKind;
  return {
      // --- quasi-static finite differences (paper eqs. 16-19) ---------------------
      {"fd_points", "1", K::Integer, 2000, 16, 200000,
       "grid points of the finite-difference solver from the mid-plane to fd_zmax", "fd"},
      {"fd_zmax", "z_inf", K::Real, 11.0, 4.0, 30.0,
       "outer grid point, as initial z / z_inf; the last cell reaches the surface sigma~ = 1",
       "fd"},
      ParamSpec{"fd_dt_max", "t~", K::Real, 0.02, 1e-6, 1.0,
                "largest time step of the finite-difference solver (BDF2), in tilde time units",
                "fd"}
          .mid_run_in({"fd"}),
  };
}

}  // namespace adl
