// The step of the 2D layer: kick-drift-kick of the neutrals, the ions carried by
// v_i = v_n + v_d (eq. 26), bared ions leaving; the step size and advance_to.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/sph2d/implicit_drift2d.hpp"
#include "solver/sph2d/magnetic_pressure.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::sph2d {

// Courant (signal speed), acceleration, ion fast-magnetosonic and drift speeds, and the
// explicit limit of the drift's diffusion, D = tau B^2 / (rho rho_i'), dt < h^2 / (2 D) C.
double Sph2dSolver::allowed_step(std::string* limiter) const {
  const double c = cfg_.courant;
  double dt = 1e30;
  const char* why = "none";
  auto take = [&](double v, const char* name) {
    if (v < dt) {
      dt = v;
      why = name;
    }
  };
  for (size_t a = 0; a < n_.size(); ++a) {
    take(c * n_.h[a] / n_.vsig[a], "courant");
    const double acc = std::hypot(n_.ax[a], n_.az[a]);
    if (acc > 0) take(c * std::sqrt(n_.h[a] / acc), "acceleration");
  }
  for (size_t a = 0; a < i_.size(); ++a) {
    if (i_.rho_n[a] <= 0.0) continue;
    const double fast = std::sqrt(1.0 + 2.0 * i_.B[a] * i_.B[a] / i_.rho_n[a]);
    take(c * i_.h[a] / fast, "magnetosonic");
    const double vd = std::hypot(i_.vdx[a], i_.vdz[a]);
    if (vd > 0) take(c * i_.h[a] / vd, "drift speed");
    if (cfg_.drift && !implicit_) {  // implicit: not a limit
      const double D = cfg_.tau * i_.B[a] * i_.B[a] / (i_.rho_n[a] * i_.rho_i[a]);
      if (D > 0) take(c * i_.h[a] * i_.h[a] / (2.0 * D), "drift diffusion");
    }
  }
  if (limiter) *limiter = why;
  return dt;
}

// Bared ions, in no neutral's neighbourhood, leave the layer (paper section 3): their flux
// is counted as escaped.
void Sph2dSolver::remove_bared_ions() {
  size_t keep = 0;
  for (size_t a = 0; a < i_.size(); ++a) {
    if (i_.covering[a] == 0.0 || i_.shepard[a] <= 0.0) {
      flux_escaped_ += i_.flux[a];
      ++ions_escaped_;
      continue;
    }
    if (keep != a) {
      i_.for_each_real([&](std::vector<double>& v) { v[keep] = v[a]; });
      i_.id[keep] = i_.id[a];
      // the neighbour list moves with its ion
      nb_start_[keep] = nb_start_[a];
      nb_count_[keep] = nb_count_[a];
    }
    ++keep;
  }
  if (keep == i_.size()) return;
  i_.for_each_real([keep](std::vector<double>& v) { v.resize(keep); });
  i_.id.resize(keep);
  if (implicit_ && keep)  // the implicit step searches the ions' cell list
    grid_i_.build(i_.x.data(), i_.z.data(), i_.h.data(), keep, cfg_.lx, grid_cell_);
}

// eq. (26): the ions move with the half-step neutral velocity at each ion (its neighbour
// weights) plus v_d; explicitly, or with the drift's stiff part implicit
// (implicit_drift2d.hpp).
void Sph2dSolver::move_ions(double dt) {
  const size_t n = i_.size();
  step_dx_.resize(n);
  step_dz_.resize(n);
  for (size_t a = 0; a < n; ++a) {
    double vx = 0, vz = 0;
    for (size_t k = nb_start_[a]; k < nb_start_[a] + nb_count_[a]; ++k) {
      vx += nb_weight_[k] * n_.vx[nb_index_[k]];
      vz += nb_weight_[k] * n_.vz[nb_index_[k]];
    }
    const double s = i_.shepard[a];
    step_dx_[a] = dt * (vx / s + i_.vdx[a]);
    step_dz_[a] = dt * (vz / s + i_.vdz[a]);
  }
  if (implicit_ && cfg_.drift) {  // (the relaxation holds the flux frozen)
    drift_k_.resize(n);
    for (size_t a = 0; a < n; ++a)
      drift_k_[a] = drift_coefficient(cfg_.tau, i_.B[a], i_.flux[a], i_.rho_n[a], i_.rho_i[a]);
    drift_iterations_ +=
        implicit_->solve(i_, grid_i_, drift_k_, pb_surface_, dt, cfg_.threads, step_dx_,
                         step_dz_).iterations;
  }
  for (size_t a = 0; a < n; ++a) {
    i_.x[a] += step_dx_[a];
    i_.z[a] += step_dz_[a];
  }
}

double Sph2dSolver::step(double dt_max) {
  remove_bared_ions();
  double dt = std::min(allowed_step(&limiter_), dt_max);
  if (!(dt > 0.0)) throw std::runtime_error("sph2d: the step is not positive");
  const double half = 0.5 * dt;
  for (size_t a = 0; a < n_.size(); ++a) {
    n_.vx[a] += half * n_.ax[a];
    n_.vz[a] += half * n_.az[a];
  }
  move_ions(dt);
  for (size_t a = 0; a < n_.size(); ++a) {
    n_.x[a] += dt * n_.vx[a];
    n_.z[a] += dt * n_.vz[a];
  }
  t_ += dt;
  compute_state();
  for (size_t a = 0; a < n_.size(); ++a) {
    n_.vx[a] += half * n_.ax[a];
    n_.vz[a] += half * n_.az[a];
  }
  ++steps_;
  dt_last_ = dt;
  return dt;
}

void Sph2dSolver::check_reachable(double t_tilde) const {
  if (!std::isfinite(t_tilde))
    throw std::runtime_error("sph2d: the target time is not a finite number");
  const double dt = dt_last_ > 0 ? dt_last_ : allowed_step(nullptr);
  const double steps = (t_tilde / cfg_.tau - t_) / dt;
  if (steps > double(cfg_.max_steps - steps_))
    throw std::runtime_error("sph2d: t~ = " + std::to_string(t_tilde) + " needs about " +
                             std::to_string(long(steps)) + " steps at the present step, more "
                             "than sph2d_max_steps = " + std::to_string(cfg_.max_steps));
}

void Sph2dSolver::advance_to(double t_tilde) {
  check_reachable(t_tilde);
  const double target = t_tilde / cfg_.tau;
  while (t_ < target * (1.0 - 1e-14)) {
    if (steps_ >= cfg_.max_steps)
      throw std::runtime_error("sph2d: sph2d_max_steps = " + std::to_string(cfg_.max_steps) +
                               " reached at t~ = " + std::to_string(time()));
    step(target - t_);
    report_progress(time());
  }
}

}  // namespace adl::sph2d
