#include "solver/sph/sph_solver.hpp"

#include <string>
#include <vector>

#include "solver/sph/ion_stepper.hpp"
#include "solver/sph/threads.hpp"

namespace adl::sph {

void SphSolver::update_parameters(const Params& p, const std::vector<std::string>& names) {
  if (names.empty()) return;
  const SphConfig fresh = SphConfig::from(p);
  const double gamma_at_start = cfg_.thermal.gamma;  // gamma_adiabatic acts on restart
  // sph_threads and sph_max_steps change no value the drift's Jacobian is made of: the kept
  // Jacobian stays (dropping it would make the results depend on the thread count, also
  // across a restart; results are bit-identical for any sph_threads)
  bool physics = false;
  for (const auto& name : names) {
    if (name != "sph_threads" && name != "sph_max_steps") physics = true;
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
    else if (find_param(name)->group == "thermal")  // the cooling terms (energy equation)
      cfg_.thermal = fresh.thermal, cfg_.thermal.gamma = gamma_at_start;
    else throw_not_mid_run(name, this->name());
  }
  if (physics) stepper_->invalidate();  // the drift's Jacobian is of the old values
  // The t~ clock keeps the units of the run's start (to_tilde_time_ is not changed), so a
  // change of gamma_ad or ion_c speeds the diffusion up in physical time, as it should.
}

}  // namespace adl::sph
