#include "solver/sph/ion_stepper.hpp"

#include <stdexcept>

#include "solver/sph/sph_common.hpp"

namespace adl::sph {

// The one place the time-step mode is read: which stepper, and the criteria of its mode.
std::unique_ptr<SphSolver::IonStepper> SphSolver::IonStepper::make(const SphConfig& c) {
  const bool kdk = c.integrator == Integrator::Kdk;
  switch (c.timestep) {
    case TimestepMode::Paper:
      return std::make_unique<ExplicitStepper>(StepLimits{true, false, false}, kdk);
    case TimestepMode::Diffusion:
      return std::make_unique<ExplicitStepper>(StepLimits{false, false, false}, kdk);
    case TimestepMode::Courant:
      return std::make_unique<ExplicitStepper>(StepLimits{false, true, false}, kdk);
    case TimestepMode::Rkl2:
      return std::make_unique<Rkl2Stepper>(StepLimits{false, true, true}, kdk);
    case TimestepMode::Implicit:
      return std::make_unique<ImplicitStepper>(StepLimits{false, true, false}, kdk);
  }
  throw std::logic_error("sph: unknown time-step mode");
}

void SphSolver::IonStepper::step_done() { carried_history_ = false; }

void SphSolver::IonStepper::invalidate() { carried_jacobian_.clear(); }

void SphSolver::IonStepper::save_arrays(SolverState& st) const {
  st.arrays.emplace_back("implicit_jacobian", carried_jacobian_);
  st.arrays.emplace_back("implicit_ids",
                         std::vector<double>(carried_ids_.begin(), carried_ids_.end()));
}

void SphSolver::IonStepper::save_scalars(SolverState& st) const {
  st.scalars.emplace_back("implicit_history", carried_history_ ? 1.0 : 0.0);
}

// the fields checked as the implicit stepper checks them, kept as it would write them
void SphSolver::IonStepper::restore(const SolverState& st) {
  carried_history_ = st.flag("implicit_history");
  ImplicitDrift check;
  if (!check.restore(st.array("implicit_jacobian")))
    st.refuse("implicit_jacobian", "is malformed (sizes, band bounds outside the matrix, or non-finite values)");
  carried_jacobian_ = check.saved();
  carried_ids_ = st.integer_array("implicit_ids", -1, 1L << 40);
}

std::string SphSolver::IonStepper::unlimited_drift_cause(const char* drift, const SphConfig& c,
                                                         const std::string& hint,
                                                         const std::string& place,
                                                         const std::string& edge) {
  return std::string("the drift is ") + drift +
         " (no h^2/2D limit), so the hydrodynamic step (sph_courant = " + fmt(c.courant) +
         ") or the discretisation rings: lower sph_courant" + hint + place + edge;
}

}  // namespace adl::sph
