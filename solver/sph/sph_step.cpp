#include "solver/sph/sph_solver.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/sph/integrator.hpp"
#include "solver/sph/ion_stepper.hpp"
#include "solver/sph/sph_common.hpp"

namespace adl::sph {

double SphSolver::allowed_step(std::string* name) const {
  if (stepper_->limits().hydrodynamic) return cfg_.courant * terms_.hydrodynamic(name);
  return cfg_.courant * terms_.smallest(name);
}

// the step of the criteria, or dt_max if smaller; the escape guard's counts
double SphSolver::start_step(double dt_max) {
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
  return dt;
}

void SphSolver::open_kick_drift(double dt) {
  for (size_t k = 0; k < n_.size(); ++k) n_.v_half[k] = n_.v[k] + 0.5 * dt * n_.acc[k];
  drift(n_.z, n_.v_half, dt);
  energy_->advance(n_, cfg_, dt);  // rates of the step's start
}

// before the closing evaluation: the predicted full-step velocity for the velocity-dependent
// terms (viscosity, eq. 26); after it: the step's
void SphSolver::close_kick(double dt) {
  for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
}

void SphSolver::euler_neutrals(double dt) {
  kick(n_.v, n_.acc, dt);
  drift(n_.z, n_.v, dt);
  energy_->advance(n_, cfg_, dt);
}

double SphSolver::step(double dt_max) {
  const double dt = start_step(dt_max);
  energy_->begin_step(n_);
  stepper_->advance(*this, dt);
  energy_->end_step(n_, dt, stepper_->kick_drift_kick());
  stepper_->step_done();
  t_ += dt;
  dt_prev_ = dt;
  ++steps_;
  return dt;
}

// sph_max_steps reached, or (every 256 steps) predicted: stop early with the cause rather
// than grind
void SphSolver::check_step_budget(double target, double t_tilde) const {
  if (steps_ >= cfg_.max_steps) {
    std::string name;
    allowed_step(&name);
    throw std::runtime_error("sph: reached sph_max_steps = " + std::to_string(cfg_.max_steps) +
                             " at t~ = " + fmt(time()) + "; the step is limited by " + name +
                             " (sph_timestep=diffusion removes the ion Alfven limit)");
  }
  if (steps_ % 256 != 0) return;
  predict_step_budget(target, t_tilde);
}

void SphSolver::check_reachable(double t_tilde) const {
  if (!std::isfinite(t_tilde))
    throw std::runtime_error("sph: t~ = " + fmt(t_tilde) +
                             " is not a time to advance to; allowed are finite times");
  predict_step_budget(t_tilde / to_tilde_time_, t_tilde);
}

void SphSolver::predict_step_budget(double target, double t_tilde) const {
  std::string name;
  const double dt = allowed_step(&name);
  const double needed = (target - t_) / dt;
  if (double(steps_) + needed > 1.05 * double(cfg_.max_steps))
    throw std::runtime_error("sph: reaching t~ = " + fmt(t_tilde) + " needs about " +
                             fmt(double(steps_) + needed) + " steps, more than sph_max_steps = " +
                             std::to_string(cfg_.max_steps) + "; the step is limited by " +
                             name + " (dt = " + fmt(dt * to_tilde_time_) + " t~)");
}

void SphSolver::Checkpoint::save(const SphSolver& s) {
  n = s.n_, i = s.i_;
  escaped = s.escaped_, entered_envelope = s.entered_envelope_, bared = s.bared_.size();
  escaped_flux = s.escaped_flux_, radiated = s.radiated(), boundary_work = s.boundary_work();
  terms = s.terms_;
  reflected = s.reflected_, z_surface[0] = s.z_surface_[0], z_surface[1] = s.z_surface_[1];
}

void SphSolver::Checkpoint::restore(SphSolver& s) const {
  s.n_ = n, s.i_ = i;
  s.escaped_ = escaped, s.entered_envelope_ = entered_envelope, s.bared_.resize(bared);
  s.escaped_flux_ = escaped_flux, s.energy_->set_books(radiated, boundary_work);
  s.terms_ = terms;
  s.reflected_ = reflected, s.z_surface_[0] = z_surface[0], s.z_surface_[1] = z_surface[1];
}

// a step that loses a quarter of the ions (or whose implicit system is singular) is taken
// again from the checkpoint with half the step, up to 10 times
void SphSolver::step_with_retries(double dt_cap) {
  checkpoint_.save(*this);
  for (int attempt = 0;; ++attempt) {
    try {
      step(dt_cap);
      return;
    } catch (const StepTooLong&) {
      if (attempt >= 10) throw;
      checkpoint_.restore(*this);
      stepper_->invalidate();
      dt_cap = 0.5 * step_dt_;
      ++rejected_steps_;
    }
  }
}

void SphSolver::check_step_health() {
  // an unstable ambipolar step shows as B overshooting back and forth, more every step
  oscillation_.observe(i_.id, i_.B, i_.flag);
  if (oscillation_.unstable()) throw std::runtime_error(oscillation_message());
  // a collapsing step is a failing run: stop with the cause instead of grinding on
  std::string name;
  const double dt_now = allowed_step(&name);
  if (dt_first_ <= 0.0) dt_first_ = dt_now;
  if (dt_now < cfg_.min_dt_ratio * dt_first_)
    throw std::runtime_error(collapse_message(dt_now, name));
}

void SphSolver::advance_to(double t_tilde) {
  if (!std::isfinite(t_tilde)) check_reachable(t_tilde);  // throws
  const double target = t_tilde / to_tilde_time_;
  while (t_ < target * (1.0 - 1e-14)) {
    check_step_budget(target, t_tilde);
    if (stepper_->retries()) step_with_retries(target - t_);
    else step(target - t_);
    report_progress(time());
    check_step_health();
  }
}

}  // namespace adl::sph
