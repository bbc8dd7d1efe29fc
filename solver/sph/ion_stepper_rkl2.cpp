#include "solver/sph/ion_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/sph/integrator.hpp"
#include "solver/sph/neighbours.hpp"

namespace adl::sph {
namespace {

// The forward-Euler limit of the SPH drift operator that RKL2 builds its stages on, in units
// of h^2/(2D). Measured at eta = 2 (explicit drift, paper case, N = 250-4000): stable at 1.6
// and 2.0, unstable (detected) at 2.4; 1.2 keeps 40 % margin (docs/sph.md).
constexpr double kRkl2ExplicitLimit = 1.2;
constexpr int kRkl2MaxStages = 32;  // per RKL2 step (Rkl2Stepper::steps_for)

}  // namespace

// Lie splitting: (1) hydrodynamics over dt, kick-drift-kick neutrals, the ions carried by
// the neutral velocity at the ions (eq. 26 first term, AB2; v_prev holds its last value);
// (2) the ambipolar drift over dt by RKL2 with the neutrals held; the closing evaluation
// gives the accelerations of the next step.
void SphSolver::Rkl2Stepper::advance(SphSolver& s, double dt) {
  Ions& i = s.i_;
  s.open_kick_drift(dt);
  if (ab2_) drift_ab2(i.z, i.v_neutral, i.v_prev, dt, s.dt_prev_);
  else drift(i.z, i.v_neutral, dt);
  i.v_prev = i.v_neutral;
  s.close_kick(dt);
  if (s.cfg_.drift) {
    // the ion state at the carried positions starts the drift; the neutral forces are
    // evaluated once, after it
    s.sort_species();
    s.compute_neutral_density();
    s.compute_ion_state();
    drift_ions(s, dt);
  }
  s.compute_state();
  s.close_kick(dt);
}

// At most kRkl2MaxStages stages per RKL2 step: a longer drift step is split into m equal
// RKL2 steps (stages ~ sqrt(dt), so m steps of dt/m cost sqrt(m) times the stages): the
// stages of a very long super-step stray far from the solution in this nonlinear particle
// problem (ions overshoot past the edge: alpha0 = 10, C x 0.01, N = 16000)
int SphSolver::Rkl2Stepper::steps_for(const SphSolver& s, double dt, double dt_explicit) const {
  const Ions& i = s.i_;
  const int s_full = rkl2::stages_for(dt, dt_explicit);
  const double ratio = double(s_full) / double(kRkl2MaxStages);
  int m = s_full > kRkl2MaxStages ? int(std::ceil(ratio * ratio)) : 1;
  // and no cloud ion drifts more than its smoothing length in one RKL2 step (the stages of a
  // step that moves ions past their neighbours stray: eps' = 0, alpha0 = 10, N = 16000)
  double reach = 0.0;  // max |v_d| dt / h
  for (size_t k = 0; k < i.size(); ++k)
    if (is_cloud(i.flag[k])) reach = std::max(reach, std::abs(i.vd[k]) * dt / i.h[k]);
  return std::max(m, int(std::ceil(reach)));
}

// The ambipolar operator: the ions move by their drift relative to the (held) neutrals,
// dz_a/dt = v_d,a(z), v_d from eq. (24)/(23) with B = Phi n frozen into the ions. This is the
// diffusion of B (physics.md eq. 4), parabolic, so RKL2 (Meyer, Balsara & Aslam 2014, eqs.
// 16-17) advances it over dt in s stages, stable for dt <= dt_e (s^2+s-2)/4 with dt_e =
// C h^2/(2D), the forward-Euler limit the diffusion mode uses. Every stage is a full ion
// state at the stage positions (sort, h, frozen field, rho_i, masses eq. 22, drift), so edge
// classification and boundary ions follow the stages. The stage vector holds the
// non-boundary ions by id (a stage may re-sort them, and a bared ion leaves the set: its rate
// is zero from then on and it is not put back).
void SphSolver::Rkl2Stepper::drift_ions(SphSolver& s, double dt) {
  Ions& i = s.i_;
  const double dt_explicit = kRkl2ExplicitLimit * s.terms_.diffusion;
  const int m = steps_for(s, dt, dt_explicit);
  const int stages = rkl2::stages_for(dt / m, dt_explicit);
  long max_id = 0;
  for (long id : i.id) max_id = std::max(max_id, id);
  if (slot_.size() < size_t(max_id + 1)) slot_.resize(size_t(max_id + 1));
  std::fill(slot_.begin(), slot_.end(), -1L);
  z_.clear();
  for (size_t k = 0; k < i.size(); ++k) {
    if (i.flag[k] == std::uint8_t(Flag::Boundary)) continue;
    slot_[size_t(i.id[k])] = long(z_.size());
    z_.push_back(i.z[k]);
  }
  const auto rate_of_state = [&](std::vector<double>& out) {
    std::fill(out.begin(), out.end(), 0.0);
    for (size_t k = 0; k < i.size(); ++k) {
      if (!is_cloud(i.flag[k])) continue;  // boundary, bared and envelope ions do not drift
      out[size_t(slot_[size_t(i.id[k])])] = i.vd[k];
    }
  };
  bool first = true;  // L(u^n): the state is already evaluated at u^n
  const auto L = [&](const std::vector<double>& y, std::vector<double>& out) {
    out.resize(y.size());
    if (!first) {
      for (size_t k = 0; k < i.size(); ++k) {
        if (i.flag[k] == std::uint8_t(Flag::Boundary)) continue;
        i.z[k] = y[size_t(slot_[size_t(i.id[k])])];
      }
      // the neutrals are held over the drift: only the ion state changes
      if (sorting_permutation(i.z, s.perm_)) i.permute(s.perm_, s.scratch_);
      s.compute_ion_state();
    }
    first = false;
    rate_of_state(out);
  };
  for (int j = 0; j < m; ++j) rkl2::step(z_, dt / m, stages, L, work_);
  for (size_t k = 0; k < i.size(); ++k) {
    if (i.flag[k] == std::uint8_t(Flag::Boundary)) continue;
    i.z[k] = z_[size_t(slot_[size_t(i.id[k])])];
  }
  stages_ += long(m) * stages;
}

std::string SphSolver::Rkl2Stepper::oscillation_cause(const SphConfig& c,
                                                      const std::string& place,
                                                      const std::string& edge) const {
  return unlimited_drift_cause("super-time-stepped", c, std::string(), place, edge);
}

}  // namespace adl::sph
