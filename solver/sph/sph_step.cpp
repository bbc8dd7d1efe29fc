#include "solver/sph/sph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/sph/sph_common.hpp"

namespace adl::sph {

double SphSolver::allowed_step(std::string* name) const {
  if (cfg_.timestep == TimestepMode::Rkl2 || cfg_.timestep == TimestepMode::Courant ||
      cfg_.timestep == TimestepMode::Implicit)
    return cfg_.courant * terms_.hydrodynamic(name);
  return cfg_.courant * terms_.smallest(name);
}

double SphSolver::step(double dt_max) {
  std::string name;
  double dt = allowed_step(&name);
  limiter_ = name;
  step_escaped_ = escaped_;  // for the escape guard in compute_ion_state
  step_ions_ = 0;
  for (auto f : i_.flag) step_ions_ += is_cloud(f);
  if (dt_max < dt) dt = dt_max, limiter_ = name + " (shortened to the output time)";
  step_dt_ = dt;
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::runtime_error("sph: the time step is " + fmt(dt) + " (limited by " + name + ")");
  // the explicit drift's step against its limit h^2/2D, at the state it starts from (rkl2
  // sub-steps the drift, so its ratio does not count)
  if (cfg_.drift && cfg_.timestep != TimestepMode::Rkl2 &&
      cfg_.timestep != TimestepMode::Implicit && std::isfinite(terms_.diffusion))
    max_diffusion_ratio_ = std::max(max_diffusion_ratio_, dt / terms_.diffusion);
  energy_->begin_step(n_);
  if (cfg_.timestep == TimestepMode::Rkl2) {
    // Lie splitting: (1) hydrodynamics over dt, kick-drift-kick neutrals, the ions carried by
    // the neutral velocity at the ions (eq. 26 first term, AB2; v_prev holds its last value);
    // (2) the ambipolar drift over dt by RKL2 with the neutrals held; the closing evaluation
    // gives the accelerations of the next step.
    for (size_t k = 0; k < n_.size(); ++k) n_.v_half[k] = n_.v[k] + 0.5 * dt * n_.acc[k];
    drift(n_.z, n_.v_half, dt);
    energy_->advance(n_, cfg_, dt);  // rates of the step's start
    if (cfg_.integrator == Integrator::Kdk) drift_ab2(i_.z, i_.v_neutral, i_.v_prev, dt, dt_prev_);
    else drift(i_.z, i_.v_neutral, dt);
    i_.v_prev = i_.v_neutral;
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
    if (cfg_.drift) {
      // the ion state at the carried positions starts the drift; the neutral forces are
      // evaluated once, after it
      sort_species();
      compute_neutral_density();
      compute_ion_state();
      drift_ions_rkl2(dt);
    }
    compute_state();
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
  } else if (cfg_.timestep == TimestepMode::Implicit) {
    // kick-drift-kick neutrals; the ions by SBDF2 with the drift's Jacobian J implicit
    // (drift_ions_implicit, implicit_drift.hpp; backward Euler where there is no history),
    // eq. (26)'s carry by the neutral velocity at the ions in the explicit part
    for (size_t k = 0; k < n_.size(); ++k) n_.v_half[k] = n_.v[k] + 0.5 * dt * n_.acc[k];
    drift(n_.z, n_.v_half, dt);
    energy_->advance(n_, cfg_, dt);  // rates of the step's start
    drift_ions_implicit(dt);
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
    compute_state();
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
  } else if (cfg_.integrator == Integrator::Kdk) {
    // kick-drift-kick for the neutrals; Adams-Bashforth 2 for the ion positions
    for (size_t k = 0; k < n_.size(); ++k) n_.v_half[k] = n_.v[k] + 0.5 * dt * n_.acc[k];
    drift(n_.z, n_.v_half, dt);
    energy_->advance(n_, cfg_, dt);  // rates of the step's start
    drift_ab2(i_.z, i_.v, i_.v_prev, dt, dt_prev_);
    i_.v_prev = i_.v;
    // predicted full-step velocity for the velocity-dependent terms (viscosity, eq. 26)
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
    compute_state();  // sorts every array, v_half included
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
  } else {
    kick(n_.v, n_.acc, dt);
    drift(n_.z, n_.v, dt);
    energy_->advance(n_, cfg_, dt);
    i_.v_prev = i_.v;
    drift(i_.z, i_.v, dt);
    compute_state();
  }
  const bool kdk = cfg_.timestep == TimestepMode::Rkl2 ||
                   cfg_.timestep == TimestepMode::Implicit || cfg_.integrator == Integrator::Kdk;
  energy_->end_step(n_, dt, kdk);
  implicit_history_ = cfg_.timestep == TimestepMode::Implicit;  // dz_prev, v_prev hold its data
  t_ += dt;
  dt_prev_ = dt;
  ++steps_;
  return dt;
}

void SphSolver::advance_to(double t_tilde) {
  const double target = t_tilde / to_tilde_time_;
  while (t_ < target * (1.0 - 1e-14)) {
    if (steps_ >= cfg_.max_steps) {
      std::string name;
      allowed_step(&name);
      throw std::runtime_error("sph: reached sph_max_steps = " + std::to_string(cfg_.max_steps) +
                               " at t~ = " + fmt(time()) + "; the step is limited by " + name +
                               " (sph_timestep=diffusion removes the ion Alfven limit)");
    }
    if (steps_ % 256 == 0) {  // predicted cost: stop early with the cause rather than grind
      std::string name;
      const double dt = allowed_step(&name);
      const double needed = (target - t_) / dt;
      if (double(steps_) + needed > 1.05 * double(cfg_.max_steps))
        throw std::runtime_error("sph: reaching t~ = " + fmt(t_tilde) + " needs about " +
                                 fmt(double(steps_) + needed) + " steps, more than sph_max_steps = " +
                                 std::to_string(cfg_.max_steps) + "; the step is limited by " +
                                 name + " (dt = " + fmt(dt * to_tilde_time_) + " t~)");
    }
    if (cfg_.timestep != TimestepMode::Rkl2 && cfg_.timestep != TimestepMode::Implicit) {
      step(target - t_);
    } else {  // a step that loses a quarter of the ions is retried with half the step
      saved_n_ = n_, saved_i_ = i_;
      const long escaped0 = escaped_, envelope0 = entered_envelope_;
      const size_t bared0 = bared_.size();
      const double escaped_flux0 = escaped_flux_, radiated0 = radiated(), work0 = boundary_work();
      const TimestepTerms terms0 = terms_;
      double dt_cap = target - t_;
      for (int attempt = 0;; ++attempt) {
        try {
          step(dt_cap);
          break;
        } catch (const StepTooLong&) {
          if (attempt >= 10) throw;
          n_ = saved_n_, i_ = saved_i_;
          escaped_ = escaped0, entered_envelope_ = envelope0, bared_.resize(bared0);
          escaped_flux_ = escaped_flux0, energy_->set_books(radiated0, work0);
          terms_ = terms0;
          implicit_.invalidate();
          dt_cap = 0.5 * step_dt_;
          ++rejected_steps_;
        }
      }
    }
    report_progress(time());
    // an unstable ambipolar step shows as B overshooting back and forth, more every step
    oscillation_.observe(i_.id, i_.B, i_.flag);
    if (oscillation_.unstable()) throw std::runtime_error(oscillation_message());
    // a collapsing step is a failing run: stop with the cause instead of grinding on
    std::string name;
    const double dt_now = allowed_step(&name);
    if (dt_first_ <= 0.0) dt_first_ = dt_now;
    if (dt_now < cfg_.min_dt_ratio * dt_first_) {
      const double rho_c = central_density() * cfg_.code.density / cfg_.tilde.density;
      std::string cause;
      if (max_diffusion_ratio_ > 1.0) {
        cause = "; the drift was stepped at up to " + fmt(max_diffusion_ratio_) +
                " x its explicit limit h^2/2D: the ambipolar term is unstable, use "
                "sph_timestep=implicit, rkl2 or diffusion";
      } else if (std::abs(rho_c / rho_c_first_ - 1.0) > 0.01) {
        cause = ": the layer is collapsing (see docs/sph.md)";
      } else {  // not the layer: name the particle that sets the step
        size_t fastest = 0;
        double rate = -1.0;
        for (size_t k = 0; k < i_.size(); ++k)
          if (is_cloud(i_.flag[k]) && std::abs(i_.v[k]) / i_.h[k] > rate)
            rate = std::abs(i_.v[k]) / i_.h[k], fastest = k;
        const double to_z = cfg_.code.length / cfg_.tilde.length;
        cause = " (unchanged): not a collapse; the fastest ion, " +
                std::to_string(i_.id[fastest]) + " (cloud ion " +
                std::to_string(cloud_rank_from_edge(i_.id[fastest])) +
                " from the layer's edge) at z~ = " + fmt(i_.z[fastest] * to_z) +
                ", drifts at " + fmt(std::abs(i_.v[fastest]) / cfg_.sound_speed) +
                " a (the neutrals end at z~ = +-" +
                fmt(std::max(std::abs(n_.z.front()), std::abs(n_.z.back())) * to_z) + ")";
      }
      throw std::runtime_error(
          "sph: the time step fell to " + fmt(dt_now * to_tilde_time_) + " t~, " +
          fmt(dt_now / dt_first_) + " of the first step (sph_min_dt_ratio = " +
          fmt(cfg_.min_dt_ratio) + "), limited by " + name + ", at t~ = " + fmt(time()) +
          " after " + std::to_string(steps_) + " steps; central density " + fmt(rho_c_first_) +
          " -> " + fmt(rho_c) + " (tilde)" + cause);
    }
  }
}

}  // namespace adl::sph
