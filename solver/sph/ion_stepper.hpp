#pragma once
// The ions' drift over one step of SphSolver, one stepper per sph_timestep (timestep.hpp),
// chosen once at construction (IonStepper::make):
//  - explicit (paper, diffusion, courant): eq. (26) by Adams-Bashforth 2 (kdk) or forward
//    Euler (simple), with the neutrals by kick-drift-kick or the simple scheme;
//  - rkl2: the neutrals carry the ions (eq. 26 first term), then the drift alone by RKL2
//    super-time-stepping with the neutrals held (Lie splitting);
//  - implicit: the drift by SBDF2 with its banded Jacobian (implicit_drift.hpp).
// Each owns its work space. The step asks it which criteria limit the step (StepLimits),
// whether a too-long step is retried, and has it advance the state over dt.
// Internal to the solver (its translation units include this); SphSolver's steppers are its
// nested classes, so they work on its state directly.
#include <memory>
#include <string>
#include <vector>

#include "solver/numerics/rkl2.hpp"
#include "solver/core/solver.hpp"
#include "solver/sph/implicit_drift.hpp"
#include "solver/sph/sph_solver.hpp"

namespace adl::sph {

// Which terms of eq. (27) and of the diffusion mode (timestep.hpp) limit the step.
struct StepLimits {
  bool alfven_ion = false;    // paper: h/v_A,ion (eq. 27 as printed) instead of h^2/2D
  bool hydrodynamic = false;  // h/|v|, h/a, h/c_ms alone
  bool carry_only = false;    // the ions' h/|v| by v_n alone (rkl2: the drift is sub-stepped)
};

class SphSolver::IonStepper {
 public:
  static std::unique_ptr<IonStepper> make(const SphConfig& c);  // by c.timestep
  explicit IonStepper(const StepLimits& limits) : limits_(limits) {}
  virtual ~IonStepper() = default;

  const StepLimits& limits() const { return limits_; }
  // the step over dt after its set-up: neutrals (u included), ions, the closing evaluation
  virtual void advance(SphSolver& s, double dt) = 0;
  virtual void step_done();                           // a step was taken
  virtual bool retries() const { return false; }      // StepTooLong: again at half the step
  virtual bool kick_drift_kick() const { return true; }  // the neutrals' scheme (boundary work)
  virtual void invalidate();  // the state changed under it: a retry, new parameters
  virtual long stages() const { return 0; }                   // rkl2: stages, all steps
  virtual double max_diffusion_ratio() const { return 0.0; }  // largest dt / (h^2/2D) so far
  // the cause of an unstable step (oscillation_message); place and edge name the ion
  virtual std::string oscillation_cause(const SphConfig& c, const std::string& place,
                                        const std::string& edge) const = 0;

  // Snapshot: every snapshot holds the implicit drift's fields (implicit_jacobian,
  // implicit_ids, implicit_history); a stepper without them writes back what it restored,
  // less the Jacobian once invalidated, and takes no history from a step.
  virtual void save_arrays(SolverState& st) const;
  virtual void save_scalars(SolverState& st) const;
  virtual void restore(const SolverState& st);

 protected:
  // the rkl2 and implicit causes: no h^2/2D limit, so the hydrodynamic step or the
  // discretisation rings
  static std::string unlimited_drift_cause(const char* drift, const SphConfig& c,
                                           const std::string& hint, const std::string& place,
                                           const std::string& edge);

 private:
  StepLimits limits_;
  std::vector<double> carried_jacobian_;
  std::vector<long> carried_ids_;
  bool carried_history_ = false;
};

// paper, diffusion, courant: the drift of eq. (26) explicit
class SphSolver::ExplicitStepper final : public SphSolver::IonStepper {
 public:
  ExplicitStepper(const StepLimits& limits, bool kdk) : IonStepper(limits), kdk_(kdk) {}
  void advance(SphSolver& s, double dt) override;
  bool kick_drift_kick() const override { return kdk_; }
  double max_diffusion_ratio() const override { return max_diffusion_ratio_; }
  std::string oscillation_cause(const SphConfig& c, const std::string& place,
                                const std::string& edge) const override;

 private:
  bool kdk_;
  double max_diffusion_ratio_ = 0.0;  // largest explicit drift step / (h^2/2D) so far
};

// rkl2: the drift dz/dt = v_d(z) over dt by RKL2 with the neutrals held
class SphSolver::Rkl2Stepper final : public SphSolver::IonStepper {
 public:
  Rkl2Stepper(const StepLimits& limits, bool ab2) : IonStepper(limits), ab2_(ab2) {}
  void advance(SphSolver& s, double dt) override;
  bool retries() const override { return true; }
  long stages() const override { return stages_; }
  std::string oscillation_cause(const SphConfig& c, const std::string& place,
                                const std::string& edge) const override;

 private:
  int steps_for(const SphSolver& s, double dt, double dt_explicit) const;  // RKL2 steps in dt
  void drift_ions(SphSolver& s, double dt);

  bool ab2_;  // the carry by Adams-Bashforth 2 (kdk), else forward Euler
  rkl2::Workspace work_;
  std::vector<double> z_;   // drifting-ion (cloud + envelope) positions
  std::vector<long> slot_;  // ion id -> index into z_ (-1: not drifting)
  long stages_ = 0;
};

// implicit: the ions' displacement over dt, the drift linearised (SBDF2, backward Euler)
class SphSolver::ImplicitStepper final : public SphSolver::IonStepper {
 public:
  ImplicitStepper(const StepLimits& limits, bool kdk) : IonStepper(limits), kdk_(kdk) {}
  void advance(SphSolver& s, double dt) override;
  void step_done() override { history_ = true; }  // dz_prev, v_prev hold its data
  bool retries() const override { return true; }
  void invalidate() override { implicit_.invalidate(); }
  std::string oscillation_cause(const SphConfig& c, const std::string& place,
                                const std::string& edge) const override;
  void save_arrays(SolverState& st) const override;
  void save_scalars(SolverState& st) const override;
  void restore(const SolverState& st) override;

 private:
  void mark_history(const SphSolver& s);     // active_, history_ok_ and ids_ for this step
  void map_responses(const SphSolver& s);    // source_, factor_, position_ for J
  void drift_ions(SphSolver& s, double dt);

  bool kdk_;  // SBDF2 with the kdk integrator only
  ImplicitDrift implicit_;
  std::vector<double> dz_;
  bool history_ = false;  // the last step was an implicit one (BDF2 has its data)
  std::vector<std::uint8_t> active_;
  std::vector<long> source_;   // whose field each ion's field follows
  std::vector<double> factor_;
  std::vector<PositionMap> position_;  // whose displacements each ion's follows
  std::vector<long> ids_;              // ion ids (-1: not drifting) at the last step
  std::vector<long> prev_index_;       // ion id -> its index at the last step (-1)
  std::vector<long> index_;            // ion id -> its index now (-1)
  std::vector<std::uint8_t> history_ok_;  // per ion: the last step's rate is history
};

}  // namespace adl::sph
