#include "solver/sph/ion_stepper.hpp"

#include <algorithm>
#include <cmath>

#include "solver/sph/integrator.hpp"
#include "solver/sph/sph_common.hpp"

namespace adl::sph {

void SphSolver::ExplicitStepper::advance(SphSolver& s, double dt) {
  // the explicit drift's step against its limit h^2/2D, at the state it starts from
  if (s.cfg_.drift && std::isfinite(s.terms_.diffusion))
    max_diffusion_ratio_ = std::max(max_diffusion_ratio_, dt / s.terms_.diffusion);
  Ions& i = s.i_;
  if (kdk_) {
    // kick-drift-kick for the neutrals; Adams-Bashforth 2 for the ion positions
    s.open_kick_drift(dt);
    drift_ab2(i.z, i.v, i.v_prev, dt, s.dt_prev_);
    i.v_prev = i.v;
    // predicted full-step velocity for the velocity-dependent terms (viscosity, eq. 26)
    s.close_kick(dt);
    s.compute_state();  // sorts every array, v_half included
    s.close_kick(dt);
  } else {  // the paper's simple scheme: forward Euler for the ions
    s.euler_neutrals(dt);
    i.v_prev = i.v;
    drift(i.z, i.v, dt);
    s.compute_state();
  }
}

std::string SphSolver::ExplicitStepper::oscillation_cause(const SphConfig& c,
                                                          const std::string& place,
                                                          const std::string& edge) const {
  if (max_diffusion_ratio_ > 1.0)
    return "the drift was stepped at up to " + fmt(max_diffusion_ratio_) +
           " x its explicit limit h^2/2D: use sph_timestep=implicit, rkl2 or diffusion" + place;
  return "the drift kept within its limit, so the hydrodynamic step (sph_courant = " +
         fmt(c.courant) + ") is beyond the neutrals' leapfrog limit: lower sph_courant" + place +
         edge;
}

}  // namespace adl::sph
