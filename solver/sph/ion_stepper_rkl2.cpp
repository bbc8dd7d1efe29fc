#include "solver/sph/sph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/physics/rkl2.hpp"
#include "solver/sph/neighbours.hpp"

namespace adl::sph {
namespace {

// The forward-Euler limit of the SPH drift operator that RKL2 builds its stages on, in units
// of h^2/(2D). Measured at eta = 2 (explicit drift, paper case, N = 250-4000): stable at 1.6
// and 2.0, unstable (detected) at 2.4; 1.2 keeps 40 % margin (docs/sph.md).
constexpr double kRkl2ExplicitLimit = 1.2;
constexpr int kRkl2MaxStages = 32;  // per RKL2 step (drift_ions_rkl2)

}  // namespace

// rkl2 mode, the ambipolar operator: the ions move by their drift relative to the (held)
// neutrals, dz_a/dt = v_d,a(z), v_d from eq. (24)/(23) with B = Phi n frozen into the ions.
// This is the diffusion of B (physics.md eq. 4), parabolic, so RKL2 (Meyer, Balsara & Aslam
// 2014, eqs. 16-17) advances it over dt in s stages, stable for dt <= dt_e (s^2+s-2)/4 with
// dt_e = C h^2/(2D), the forward-Euler limit the diffusion mode uses. Every stage is a full
// compute_state at the stage positions (sort, h, frozen field, rho_i, masses eq. 22, drift),
// so edge classification and boundary ions follow the stages. The stage vector holds the
// non-boundary ions by id (a stage may re-sort them, and a bared ion leaves the set: its rate
// is zero from then on and it is not put back).
void SphSolver::drift_ions_rkl2(double dt) {
  // At most kRkl2MaxStages stages per RKL2 step: a longer drift step is split into m equal
  // RKL2 steps (stages ~ sqrt(dt), so m steps of dt/m cost sqrt(m) times the stages): the
  // stages of a very long super-step stray far from the solution in this nonlinear particle
  // problem (ions overshoot past the edge: alpha0 = 10, C x 0.01, N = 16000)
  const double dt_explicit = kRkl2ExplicitLimit * terms_.diffusion;
  const int s_full = rkl2::stages_for(dt, dt_explicit);
  const double ratio = double(s_full) / double(kRkl2MaxStages);
  int m = s_full > kRkl2MaxStages ? int(std::ceil(ratio * ratio)) : 1;
  // and no cloud ion drifts more than its smoothing length in one RKL2 step (the stages of a
  // step that moves ions past their neighbours stray: eps' = 0, alpha0 = 10, N = 16000)
  double reach = 0.0;  // max |v_d| dt / h
  for (size_t k = 0; k < i_.size(); ++k)
    if (is_cloud(i_.flag[k])) reach = std::max(reach, std::abs(i_.vd[k]) * dt / i_.h[k]);
  m = std::max(m, int(std::ceil(reach)));
  const int s = rkl2::stages_for(dt / m, dt_explicit);
  long max_id = 0;
  for (long id : i_.id) max_id = std::max(max_id, id);
  if (rkl2_slot_.size() < size_t(max_id + 1)) rkl2_slot_.resize(size_t(max_id + 1));
  std::fill(rkl2_slot_.begin(), rkl2_slot_.end(), -1L);
  rkl2_z_.clear();
  for (size_t k = 0; k < i_.size(); ++k) {
    if (i_.flag[k] == std::uint8_t(Flag::Boundary)) continue;
    rkl2_slot_[size_t(i_.id[k])] = long(rkl2_z_.size());
    rkl2_z_.push_back(i_.z[k]);
  }
  const auto rate_of_state = [&](std::vector<double>& out) {
    std::fill(out.begin(), out.end(), 0.0);
    for (size_t k = 0; k < i_.size(); ++k) {
      if (!is_cloud(i_.flag[k])) continue;  // boundary, bared and envelope ions do not drift
      out[size_t(rkl2_slot_[size_t(i_.id[k])])] = i_.vd[k];
    }
  };
  bool first = true;  // L(u^n): the state is already evaluated at u^n
  const auto L = [&](const std::vector<double>& y, std::vector<double>& out) {
    out.resize(y.size());
    if (!first) {
      for (size_t k = 0; k < i_.size(); ++k) {
        if (i_.flag[k] == std::uint8_t(Flag::Boundary)) continue;
        i_.z[k] = y[size_t(rkl2_slot_[size_t(i_.id[k])])];
      }
      // the neutrals are held over the drift: only the ion state changes
      if (sorting_permutation(i_.z, perm_)) i_.permute(perm_, scratch_);
      compute_ion_state();
    }
    first = false;
    rate_of_state(out);
  };
  for (int j = 0; j < m; ++j) rkl2::step(rkl2_z_, dt / m, s, L, rkl2_work_);
  for (size_t k = 0; k < i_.size(); ++k) {
    if (i_.flag[k] == std::uint8_t(Flag::Boundary)) continue;
    i_.z[k] = rkl2_z_[size_t(rkl2_slot_[size_t(i_.id[k])])];
  }
  rkl2_stages_ += long(m) * s;
}

}  // namespace adl::sph
