#include "solver/sph/sph_solver.hpp"

#include <algorithm>
#include <vector>

#include "solver/sph/sph_common.hpp"

namespace adl::sph {

// implicit mode: the ions' displacement over dt, eq. (26) with the drift implicit about the
// state of the step's start (implicit_drift.hpp): SBDF2 with the last step's rate (v_prev)
// and displacement (dz_prev); backward Euler where that history does not hold (below).
void SphSolver::drift_ions_implicit(double dt) {
  const size_t n = i_.size();
  implicit_active_.resize(n);
  for (size_t k = 0; k < n; ++k) implicit_active_[k] = cfg_.drift && is_cloud(i_.flag[k]) ? 1 : 0;
  // the same ions drifting in the same order as at the last step's start? Per ion: are its
  // neighbours (within the Jacobian's half-width, boundary ions aside) the same drifting ions
  // in the same order? Where not, the last step's rate is no history (a neighbour left or
  // changed its kind: its field jumps), and the row takes the linearised BDF2 form (with
  // C x 0.01 at N = 16000 the edge ions' drift rang and grew otherwise).
  bool same_ions = implicit_ids_.size() == n;
  for (size_t k = 0; k < n && same_ions; ++k)
    same_ions = implicit_ids_[k] == (implicit_active_[k] ? i_.id[k] : -1);
  implicit_history_ok_.assign(n, 1);
  if (!same_ions) {
    long max_id = 0;  // id -> index, then and now
    for (long id : i_.id) max_id = std::max(max_id, id);
    for (long id : implicit_ids_) max_id = std::max(max_id, id);
    implicit_prev_index_.assign(size_t(max_id + 1), -1);
    for (size_t k = 0; k < implicit_ids_.size(); ++k)
      if (implicit_ids_[k] >= 0) implicit_prev_index_[size_t(implicit_ids_[k])] = long(k);
    implicit_index_.assign(size_t(max_id + 1), -1);
    for (size_t k = 0; k < n; ++k)
      if (i_.id[k] >= 0) implicit_index_[size_t(i_.id[k])] = long(k);
    const long reach = std::max(implicit_.half_width(), 8);
    for (size_t k = 0; k < n; ++k) {
      if (!implicit_active_[k]) continue;
      const long pk = implicit_prev_index_[size_t(i_.id[k])];
      bool ok = pk >= 0;
      for (long j = -reach; j <= reach && ok; ++j) {
        // now: the ion j places away drifted j places away then; then: likewise now
        const long m = long(k) + j;
        if (m >= 0 && m < long(n) && i_.flag[size_t(m)] != std::uint8_t(Flag::Boundary)) {
          const long pm = implicit_active_[size_t(m)] ? implicit_prev_index_[size_t(i_.id[size_t(m)])] : -1;
          ok = pm >= 0 && pm - pk == j;
        }
        const long q = pk + j;
        if (ok && q >= 0 && q < long(implicit_ids_.size()) && implicit_ids_[size_t(q)] >= 0) {
          const long cq = implicit_index_[size_t(implicit_ids_[size_t(q)])];
          ok = cq >= 0 && cq - long(k) == j && implicit_active_[size_t(cq)];
        }
      }
      implicit_history_ok_[k] = ok ? 1 : 0;
    }
    implicit_.invalidate();  // a Jacobian of an earlier step serves only the same ions
    implicit_ids_.resize(n);
    for (size_t k = 0; k < n; ++k) implicit_ids_[k] = implicit_active_[k] ? i_.id[k] : -1;
  }
  // Backward Euler instead of SBDF2 on the first step and the first after another mode, and
  // after a step more than twice the last (variable-step BDF2 is zero-stable for
  // dt/dt_prev < 1 + 2^1/2 only: frames every few steps cut steps short)
  constexpr double kMaxStepRatio = 2.0;
  const bool bdf2 = implicit_history_ && cfg_.integrator == Integrator::Kdk && dt_prev_ > 0.0 &&
                    dt <= kMaxStepRatio * dt_prev_;
  const DriftInputs din = drift_inputs();
  // the field's and the positions' response, read only when J is assembled: cloud and
  // envelope ions their own Phi n and displacement; boundary ions as they are built
  // (boundary_rule): its position map, the edge ion's field times field_scale (envelope
  // mode: from rho_n alone, no response)
  if (implicit_.will_assemble(n, cfg_.jacobian_reuse)) {
    implicit_source_.resize(n);
    implicit_factor_.resize(n);
    implicit_position_.resize(n);
    for (size_t k = 0; k < n; ++k) {
      implicit_source_[k] = long(k);
      implicit_factor_[k] = i_.flux[k];
      implicit_position_[k] = {{long(k), long(k)}, {1.0, 0.0}};
      if (i_.flag[k] != std::uint8_t(Flag::Boundary)) continue;
      const BoundaryRule r = boundary_rule(k);
      implicit_position_[k] = r.position;
      implicit_source_[k] = long(r.edge);
      implicit_factor_[k] = i_.flux[r.edge] * r.field_scale;
    }
  }
  ImplicitDriftState st{&i_.z,    &i_.h,     &i_.flux,  &i_.B,
                        &i_.mass, &i_.rho_i, &i_.rho_n, &implicit_active_};
  st.field_source = &implicit_source_;
  st.field_factor = &implicit_factor_;
  st.position_map = &implicit_position_;
  if (!implicit_.step(st, din, dt, bdf2 ? dt / dt_prev_ : 0.0, i_.v, i_.v_prev, i_.dz_prev,
                      implicit_dz_, cfg_.jacobian_reuse, &implicit_history_ok_))
    throw StepTooLong("sph: the implicit drift's system is singular at t~ = " + fmt(time()) +
                      " (dt~ = " + fmt(dt * to_tilde_time_) + "): the step is too long for "
                      "its linearisation");
  i_.v_prev = i_.v;
  for (size_t k = 0; k < n; ++k) {
    i_.z[k] += implicit_dz_[k];
    i_.dz_prev[k] = implicit_dz_[k];
  }
}

}  // namespace adl::sph
