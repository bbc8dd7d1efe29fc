#include "solver/sph/sph_solver.hpp"

#include <string>
#include <vector>

#include "solver/sph/ion_stepper.hpp"
#include "solver/sph/threads.hpp"

namespace adl::sph {

std::vector<std::string> SphSolver::update_parameters(const Params& p,
                                                      const std::vector<std::string>& changed) {
  const SphConfig fresh = SphConfig::from(p);
  std::vector<std::string> not_applied;
  const double gamma_now = cfg_.thermal.gamma;  // gamma_adiabatic acts on restart only
  for (const auto& name : changed) {
    if (name == "gamma_ad") cfg_.gamma_ad = fresh.gamma_ad;
    else if (name == "ion_c") cfg_.ion_c = fresh.ion_c;
    else if (name == "ion_c_prime") cfg_.ion_c_prime = fresh.ion_c_prime;
    else if (name == "sph_courant") cfg_.courant = fresh.courant;
    else if (name == "sph_drift") cfg_.drift = fresh.drift;
    else if (name == "sph_gravity") cfg_.gravity = fresh.gravity;
    else if (name == "sph_drift_formula") cfg_.drift_formula = fresh.drift_formula;
    else if (name == "sph_av_alpha" || name == "sph_av_beta") cfg_.viscosity = fresh.viscosity;
    else if (name == "sph_ion_av_alpha" || name == "sph_ion_av_beta") cfg_.ion_viscosity = fresh.ion_viscosity;
    else if (name == "sph_max_steps") cfg_.max_steps = fresh.max_steps;
    else if (name == "sph_jacobian_reuse") cfg_.jacobian_reuse = fresh.jacobian_reuse;
    else if (name == "sph_threads") set_particle_threads(cfg_.threads = fresh.threads);
    else if (name != "energy_equation" && name != "gamma_adiabatic" && find_param(name) &&
             find_param(name)->group == "thermal" && cfg_.energy)
      cfg_.thermal = fresh.thermal, cfg_.thermal.gamma = gamma_now;  // cooling terms at once
    else not_applied.push_back(name);
  }
  if (!changed.empty()) stepper_->invalidate();  // the drift's Jacobian is of the old values
  // The t~ clock keeps the units of the run's start (to_tilde_time_ is not changed), so a
  // change of gamma_ad or ion_c speeds the diffusion up in physical time, as it should.
  return not_applied;
}

}  // namespace adl::sph
