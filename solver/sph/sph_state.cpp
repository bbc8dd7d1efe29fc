#include "solver/sph/sph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/sph/boundaries.hpp"
#include "solver/sph/density.hpp"
#include "solver/sph/forces.hpp"
#include "solver/sph/ion_stepper.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/sph/sph_common.hpp"

namespace adl::sph {

void SphSolver::sort_species() {
  if (sorting_permutation(n_.z, perm_)) n_.permute(perm_, scratch_);
  if (sorting_permutation(i_.z, perm_)) i_.permute(perm_, scratch_);
}

void SphSolver::compute_state() {
  if (cfg_.closed()) place_boundary_neutrals();
  sort_species();
  energy_->set_boundary(n_);
  compute_neutral_density();
  compute_ion_state();
  compute_neutral_forces();
  compute_timestep_terms();
  check_finite();
}

// Neutral density by summation with adaptive h (density.hpp).
void SphSolver::compute_neutral_density() {
  const SmoothingIteration it = density_and_smoothing_length(n_.z, n_.mass, n_.h, n_.rho,
                                                             cfg_.eta, cfg_.h_tolerance);
  if (!it.converged)
    throw std::runtime_error("sph: the neutral smoothing-length iteration did not converge (last "
                             "relative change " + fmt(it.max_rel_change) + ")");
}

// Everything on the ions for the current positions of both species (both sorted): cross
// smoothing lengths, bared and escaping ions, boundary ions, frozen field, neutral density at
// the ions, rho_i (eq. 2), masses (eq. 22), neutral velocity at the ions and the drift
// (eq. 24/23), ion velocity (eq. 26). The RKL2 stages call this alone (neutrals held).
void SphSolver::compute_ion_state() {
  // ions: smoothing length for the neutral neighbours; bared ions before the sums
  if (cfg_.closed()) confine_ions();  // closed: no ion leaves, none is bared
  interpolate_smoothing_length(i_.z, n_.z, n_.h, i_.h_cross);
  // bared ions leave the layer (their flux is booked as escaped); envelope ions freeze in
  const EdgeEvents ev =
      cfg_.closed()
          ? EdgeEvents{}
          : classify_edge_ions(i_.z, i_.h_cross, n_.z, n_.flag, cfg_.edge_ions_escape, i_.flag);
  for (size_t k : ev.bared) {
    const double to_z = cfg_.code.length / cfg_.tilde.length;
    const double to_v = to_z / to_tilde_time_;  // code velocity -> z~ per t~
    const double to_flux = cfg_.code.B * cfg_.code.length / (cfg_.tilde.B * cfg_.tilde.length);
    bared_.push_back({time(), steps_, i_.id[k], i_.z[k] * to_z, i_.v[k] * to_v, i_.flux[k] * to_flux});
    escaped_flux_ += i_.flux[k];
    ++escaped_;
  }
  entered_envelope_ += ev.envelope;
  // a quarter of the ions gone within one step is not diffusion but a step too long for the
  // drift (super-time-stepping stages far from the solution): stop and say so
  if (step_ions_ > 0 && double(escaped_ - step_escaped_) > 0.25 * double(step_ions_))
    throw StepTooLong(
        "sph: " + std::to_string(escaped_ - step_escaped_) + " of " + std::to_string(step_ions_) +
        " ions left the layer within one step (t~ = " + fmt(time()) + ", dt~ = " +
        fmt(step_dt_ * to_tilde_time_) + ", " + fmt(step_dt_ / terms_.diffusion) +
        " x the drift's explicit limit h^2/2D): the step is too long for the drift; lower "
        "sph_courant or use sph_timestep=diffusion");
  rebuild_boundary_ions();
  interpolate_smoothing_length(i_.z, n_.z, n_.h, i_.h_cross);
  // frozen-in field on the ions
  frozen_field(i_.z, i_.flux, i_.h, i_.number, i_.B, cfg_.eta, cfg_.h_tolerance);
  // neutral density at the ions, ion density eq. (2), ion masses eq. (22)
  // neutral density at the ions, and the eq. (26) first term (Shepard-normalised)
  neutral_density_and_velocity_at(i_.z, i_.h_cross, n_.z, n_.mass, n_.rho, n_.v, i_.rho_n,
                                  i_.v_neutral);
  for (size_t k = 0; k < i_.size(); ++k) {
    i_.rho_n[k] = std::max(i_.rho_n[k], rho_floor_);
    i_.rho_i[k] = ion_density(i_.rho_n[k], cfg_.ion_c, cfg_.ion_c_prime);
  }
  extrapolate_boundary_field();
  for (size_t k = 0; k < i_.size(); ++k)  // boundary ions: volume 1/n like the cloud ions
    if (!is_cloud(i_.flag[k])) i_.mass[k] = i_.rho_i[k] / i_.number[k];
  update_ion_masses(i_.z, i_.h, i_.rho_i, i_.mass, i_.rho_sum);
  // eq. (26) first term; drift eq. (24) or (23)
  drift_velocity(i_.z, i_.h, i_.mass, i_.rho_i, i_.B, i_.v, i_.rho_n, drift_inputs(), i_.vd);
  const bool ok_vd = extrapolate_from_cloud(i_.z, i_.flag, i_.vd);
  if (cfg_.closed()) mirror_boundary_drift();
  const bool ok_vn = extrapolate_from_cloud(i_.z, i_.flag, i_.v_neutral);
  if (!ok_vd || !ok_vn)
    throw std::runtime_error("sph: fewer than two cloud ions left on one side of the layer; "
                             "the boundary extrapolation has nothing to start from");
  for (size_t k = 0; k < i_.size(); ++k)
    i_.v[k] = i_.v_neutral[k] + (cfg_.drift && is_cloud(i_.flag[k]) ? i_.vd[k] : 0.0);  // (26)
}

DriftInputs SphSolver::drift_inputs() const {
  DriftInputs din;
  din.gamma_ad = cfg_.gamma_ad;
  din.mu0 = kMu0;
  din.formula = cfg_.drift_formula;
  din.viscosity = cfg_.ion_viscosity;
  din.signal_speed = cfg_.sound_speed;
  din.gradient_correction = cfg_.gradient_correction;
  return din;
}

// Neutral accelerations: drift at the neutrals (Neville), drag, pressure + viscosity, gravity
// eq. (25), boundary-neutral extrapolation.
void SphSolver::compute_neutral_forces() {
  // neutrals: drift by Neville interpolation from the nearest ions, drag, pressure, gravity
  interpolate_from_nearest(n_.z, i_.z, i_.vd, cfg_.neville_points, n_.vd);
  for (size_t k = 0; k < n_.size(); ++k) {
    n_.rho_i[k] = ion_density(n_.rho[k], cfg_.ion_c, cfg_.ion_c_prime);
    n_.acc_drag[k] = cfg_.gamma_ad * n_.rho_i[k] * n_.vd[k];  // a_drag = gamma rho_i v_d
  }
  energy_->pressure(n_, cfg_);  // a^2 rho, or (gamma - 1) rho u with du/dt (energy.hpp)
  layer_gravity(n_.z, n_.mass, kG, n_.acc_gravity, n_.sigma);  // sigma also for the outputs
  if (cfg_.closed()) closed_boundary_pressure();  // the envelope's weight less B_s^2/2mu0
  if (!cfg_.gravity) std::fill(n_.acc_gravity.begin(), n_.acc_gravity.end(), 0.0);
  // boundary neutrals: pressure and drag of the outermost cloud neutral (constant) or the
  // paper's linear extrapolation; gravity is their own
  const int bn_order = cfg_.boundary_linear ? 1 : 0;
  extrapolate_from_cloud(n_.z, n_.flag, n_.acc_pressure, bn_order);
  extrapolate_from_cloud(n_.z, n_.flag, n_.acc_drag, bn_order);
  for (size_t k = 0; k < n_.size(); ++k)
    n_.acc[k] = n_.acc_pressure[k] + n_.acc_drag[k] + n_.acc_gravity[k];
}

void SphSolver::compute_timestep_terms() {
  // time-step terms, eq. (27) (+ the diffusion-mode limits)
  TimestepTerms t;
  const std::vector<double>& c_n = energy_->sound_speed();  // energy equation: per particle
  const StepLimits& limits = stepper_->limits();
  t.paper_mode = limits.alfven_ion;
  for (size_t k = 0; k < n_.size(); ++k) {
    const double h = n_.h[k];
    if (n_.v[k] != 0.0) t.include(t.velocity, h / std::abs(n_.v[k]));
    t.include(t.sound, h / c_n[k]);
  }
  // the sound speed at the ions for the magnetosonic term (energy equation: per particle)
  energy_->sound_speed_at_ions(i_.z, n_, cfg_);
  const std::vector<double>& c_i = energy_->ion_sound_speed();
  for (size_t k = 0; k < i_.size(); ++k) {
    if (!is_cloud(i_.flag[k])) continue;
    const double h = std::min(i_.h[k], i_.h_cross[k]);
    const double B2 = i_.B[k] * i_.B[k];
    // rkl2: the drift part of eq. (26) is advanced by the RKL2 stages (bounded by the diffusion
    // limit), so only the neutral velocity at the ion limits the hydrodynamic step
    const double v_ion = limits.carry_only ? i_.v_neutral[k] : i_.v[k];
    if (v_ion != 0.0) t.include(t.velocity, h / std::abs(v_ion));
    const double cs = std::max(c_i[k], 0.0);
    t.include(t.magnetosonic, i_.h_cross[k] / std::sqrt(cs * cs + B2 / (kMu0 * i_.rho_n[k])));
    if (limits.alfven_ion) {
      t.include(t.alfven_ion, h / std::sqrt(B2 / (kMu0 * i_.rho_i[k])));
    } else {
      if (cfg_.drift && B2 > 0.0) {
        const double D = B2 / (kMu0 * cfg_.gamma_ad * i_.rho_i[k] * i_.rho_n[k]);
        t.include(t.diffusion, h * h / (2.0 * D));
      }
    }
  }
  terms_ = t;

}

void SphSolver::check_finite() const {
  for (size_t k = 0; k < n_.size(); ++k)
    if (!std::isfinite(n_.z[k]) || !std::isfinite(n_.acc[k]) || !(n_.rho[k] > 0.0))
      throw std::runtime_error("sph: neutral particle " + std::to_string(n_.id[k]) +
                               " has a non-finite position, acceleration or density at step " +
                               std::to_string(steps_));
  for (size_t k = 0; k < i_.size(); ++k)
    if (!std::isfinite(i_.z[k]) || !std::isfinite(i_.B[k]) || !std::isfinite(i_.v[k]))
      throw std::runtime_error("sph: ion " + std::to_string(i_.id[k]) +
                               " has a non-finite position, field or velocity at step " +
                               std::to_string(steps_) + " (flag " +
                               std::to_string(int(i_.flag[k])) + ")");
}

}  // namespace adl::sph
