#include "solver/sph/ion_stepper.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/sph/sph_common.hpp"

namespace adl::sph {

// kick-drift-kick neutrals; the ions by SBDF2 with the drift's Jacobian J implicit
// (drift_ions, implicit_drift.hpp; backward Euler where there is no history), eq. (26)'s
// carry by the neutral velocity at the ions in the explicit part
void SphSolver::ImplicitStepper::advance(SphSolver& s, double dt) {
  s.open_kick_drift(dt);
  drift_ions(s, dt);
  s.close_kick(dt);
  s.compute_state();
  s.close_kick(dt);
}

// The same ions drifting in the same order as at the last step's start? Per ion: are its
// neighbours (within the Jacobian's half-width, boundary ions aside) the same drifting ions
// in the same order? Where not, the last step's rate is no history (a neighbour left or
// changed its kind: its field jumps), and the row takes the linearised BDF2 form (with
// C x 0.01 at N = 16000 the edge ions' drift rang and grew otherwise).
void SphSolver::ImplicitStepper::mark_history(const SphSolver& s) {
  const Ions& i = s.i_;
  const size_t n = i.size();
  active_.resize(n);
  for (size_t k = 0; k < n; ++k) active_[k] = s.cfg_.drift && is_cloud(i.flag[k]) ? 1 : 0;
  bool same_ions = ids_.size() == n;
  for (size_t k = 0; k < n && same_ions; ++k)
    same_ions = ids_[k] == (active_[k] ? i.id[k] : -1);
  history_ok_.assign(n, 1);
  if (same_ions) return;
  long max_id = 0;  // id -> index, then and now
  for (long id : i.id) max_id = std::max(max_id, id);
  for (long id : ids_) max_id = std::max(max_id, id);
  prev_index_.assign(size_t(max_id + 1), -1);
  for (size_t k = 0; k < ids_.size(); ++k)
    if (ids_[k] >= 0) prev_index_[size_t(ids_[k])] = long(k);
  index_.assign(size_t(max_id + 1), -1);
  for (size_t k = 0; k < n; ++k)
    if (i.id[k] >= 0) index_[size_t(i.id[k])] = long(k);
  const long reach = std::max(implicit_.half_width(), 8);
  for (size_t k = 0; k < n; ++k) {
    if (!active_[k]) continue;
    const long pk = prev_index_[size_t(i.id[k])];
    bool ok = pk >= 0;
    for (long j = -reach; j <= reach && ok; ++j) {
      // now: the ion j places away drifted j places away then; then: likewise now
      const long m = long(k) + j;
      if (m >= 0 && m < long(n) && i.flag[size_t(m)] != std::uint8_t(Flag::Boundary)) {
        const long pm = active_[size_t(m)] ? prev_index_[size_t(i.id[size_t(m)])] : -1;
        ok = pm >= 0 && pm - pk == j;
      }
      const long q = pk + j;
      if (ok && q >= 0 && q < long(ids_.size()) && ids_[size_t(q)] >= 0) {
        const long cq = index_[size_t(ids_[size_t(q)])];
        ok = cq >= 0 && cq - long(k) == j && active_[size_t(cq)];
      }
    }
    history_ok_[k] = ok ? 1 : 0;
  }
  implicit_.invalidate();  // a Jacobian of an earlier step serves only the same ions
  ids_.resize(n);
  for (size_t k = 0; k < n; ++k) ids_[k] = active_[k] ? i.id[k] : -1;
}

// the field's and the positions' response, read only when J is assembled: cloud and
// envelope ions their own Phi n and displacement; boundary ions as they are built
// (boundary_rule): its position map, the edge ion's field times field_scale (envelope
// mode: from rho_n alone, no response)
void SphSolver::ImplicitStepper::map_responses(const SphSolver& s) {
  const Ions& i = s.i_;
  const size_t n = i.size();
  source_.resize(n);
  factor_.resize(n);
  position_.resize(n);
  for (size_t k = 0; k < n; ++k) {
    source_[k] = long(k);
    factor_[k] = i.flux[k];
    position_[k] = {{long(k), long(k)}, {1.0, 0.0}};
    if (i.flag[k] != std::uint8_t(Flag::Boundary)) continue;
    const BoundaryRule r = s.boundary_rule(k);
    position_[k] = r.position;
    source_[k] = long(r.edge);
    factor_[k] = i.flux[r.edge] * r.field_scale;
  }
}

// The ions' displacement over dt, eq. (26) with the drift implicit about the state of the
// step's start (implicit_drift.hpp): SBDF2 with the last step's rate (v_prev) and
// displacement (dz_prev); backward Euler where that history does not hold (mark_history).
void SphSolver::ImplicitStepper::drift_ions(SphSolver& s, double dt) {
  Ions& i = s.i_;
  const size_t n = i.size();
  mark_history(s);
  // Backward Euler instead of SBDF2 on the first step and the first after another mode, and
  // after a step more than twice the last (variable-step BDF2 is zero-stable for
  // dt/dt_prev < 1 + 2^1/2 only: frames every few steps cut steps short)
  constexpr double kMaxStepRatio = 2.0;
  const double dt_prev = s.dt_prev_;
  const bool bdf2 = history_ && kdk_ && dt_prev > 0.0 && dt <= kMaxStepRatio * dt_prev;
  const DriftInputs din = s.drift_inputs();
  if (implicit_.will_assemble(n, s.cfg_.jacobian_reuse)) map_responses(s);
  ImplicitDriftState st{&i.z, &i.h, &i.flux, &i.B, &i.mass, &i.rho_i, &i.rho_n, &active_};
  st.field_source = &source_;
  st.field_factor = &factor_;
  st.position_map = &position_;
  if (!implicit_.step(st, din, dt, bdf2 ? dt / dt_prev : 0.0, i.v, i.v_prev, i.dz_prev, dz_,
                      s.cfg_.jacobian_reuse, &history_ok_))
    throw StepTooLong("sph: the implicit drift's system is singular at t~ = " + fmt(s.time()) +
                      " (dt~ = " + fmt(dt * s.to_tilde_time_) + "): the step is too long for "
                      "its linearisation");
  i.v_prev = i.v;
  for (size_t k = 0; k < n; ++k) {
    i.z[k] += dz_[k];
    i.dz_prev[k] = dz_[k];
  }
}

std::string SphSolver::ImplicitStepper::oscillation_cause(const SphConfig& c,
                                                          const std::string& place,
                                                          const std::string& edge) const {
  const std::string hint =
      c.jacobian_reuse > 1 ? " or take a fresh drift Jacobian every step (sph_jacobian_reuse = 1; "
                             "now " + std::to_string(c.jacobian_reuse) + ")"
                           : std::string();
  return unlimited_drift_cause("implicit", c, hint, place, edge);
}

void SphSolver::ImplicitStepper::save_arrays(SolverState& st) const {
  st.arrays.emplace_back("implicit_jacobian", implicit_.saved());  // the kept J
  st.arrays.emplace_back("implicit_ids", std::vector<double>(ids_.begin(), ids_.end()));
}

void SphSolver::ImplicitStepper::save_scalars(SolverState& st) const {
  st.scalars.emplace_back("implicit_history", history_ ? 1.0 : 0.0);
}

void SphSolver::ImplicitStepper::restore(const SolverState& st) {
  history_ = st.flag("implicit_history");
  if (!implicit_.restore(st.array("implicit_jacobian")))
    st.refuse("implicit_jacobian", "is malformed (sizes, band bounds outside the matrix, or non-finite values)");
  ids_ = st.integer_array("implicit_ids", -1, 1L << 40);
}

}  // namespace adl::sph
