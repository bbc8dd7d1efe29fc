#pragma once
// Two-fluid SPH of the self-gravitating magnetised layer (paper section 3, Fig. 3),
// isothermal or with the energy equation (eq. 28; thermodynamics.hpp). Neutral and ion particles, N/2 each; code units inside ([l] = 200 AU,
// [t] = 1e3 yr, G = mu0 = 1), tilde units (eq. 15) at the interface.
// One evaluation of the state (compute_state):
//   sort both species (neighbours.hpp) -> neutral density and h (density.hpp)
//   -> ions' cross smoothing length, bared ions (boundaries.hpp) -> frozen-in B on the ions
//   -> neutral density at the ions, rho_i by eq. (2), ion masses by eq. (22)
//   -> neutral velocity at the ions and drift eq. (24)/(23) -> ion velocity eq. (26)
//   -> drift at the neutrals (Neville), drag gamma rho_i v_d, pressure + viscosity,
//      gravity eq. (25) -> boundary extrapolation -> time-step terms eq. (27).
// One step (step): the neutrals by kick-drift-kick (or the simple scheme), the ions by the
// stepper of sph_timestep (ion_stepper.hpp), closed by one evaluation.
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/core/params.hpp"
#include "solver/physics/thermal.hpp"
#include "solver/sph/implicit_drift.hpp"
#include "solver/core/solver.hpp"
#include "solver/sph/integrator.hpp"
#include "solver/sph/ions.hpp"
#include "solver/sph/particle_table.hpp"
#include "solver/sph/particles.hpp"
#include "solver/sph/stability.hpp"
#include "solver/sph/thermodynamics.hpp"
#include "solver/sph/timestep.hpp"
#include "solver/core/units.hpp"

namespace adl::sph {

// Everything the solver needs, in code units, derived from the parameter table.
struct SphConfig {
  long particles = 1000;
  double rho0 = 0, sound_speed = 0, alpha0 = 1, gamma_ad = 0, ion_c = 0, ion_c_prime = 0;
  double z_inf = 0, sigma_inf = 0;  // code units
  bool drift = true;
  bool gravity = true;  // eq. (25) on the neutrals
  DriftFormula drift_formula = DriftFormula::Eq24;
  TimestepMode timestep = TimestepMode::Implicit;
  Integrator integrator = Integrator::Kdk;
  double courant = 0.6, eta = 2.0, h_tolerance = 1e-6;
  Viscosity viscosity, ion_viscosity;
  int neville_points = 4;
  int jacobian_reuse = 8;  // implicit mode: steps per drift Jacobian
  double cloud_edge = 4.5, boundary_depth = 4.0;
  long max_steps = 20000000;
  double min_dt_ratio = 1e-2;           // stop when the step falls below this share of the first
  int threads = 1;                      // OpenMP threads on the particle loops (threads.hpp)
  double relax_dynamical_times = 2.0;   // damped relaxation before t = 0
  bool sqrt_density_placement = true;    // particle spacing ~ rho^{-1/2} (else equal mass)
  bool gradient_correction = true;       // normalised field gradient in the drift
  // Closed: no ion and no flux leaves the cloud; the boundary ions mirror the cloud ions
  // about the neutrals' surface, the boundary neutrals follow the edge neutral's volume and
  // carry the envelope's weight less the edge field's pressure (boundaries.cpp, docs/sph.md)
  enum class BoundaryField { Constant, Alpha, Envelope, Closed };
  BoundaryField boundary_field = BoundaryField::Envelope;  // field of the boundary ions
  bool closed() const { return boundary_field == BoundaryField::Closed; }
  bool boundary_pair_spacing = false;    // boundary ions at the edge pair's spacing (else 1/n_edge)
  bool edge_ions_escape = true;          // ions beyond the neutral edge leave (else freeze)
  bool boundary_linear = false;          // boundary-neutral accelerations: linear (paper) or constant
  // Energy equation (eq. 28; parameter energy_equation): u per neutral, p = (gamma-1) rho u,
  // the net cooling of thermal.hpp implicit per particle. Off: isothermal, p = a^2 rho.
  bool energy = false;
  thermal::ThermalConfig thermal{};  // gamma_adiabatic, the switched terms, coefficients
  double initial_u_factor = 1.0;     // u x this after the relaxation (1: equilibrium; tests)
  CodeUnits code{};
  TildeUnits tilde{};
  static SphConfig from(const Params& p);
};

// Energies of the layer per unit area (code units, [m][l]^-2 [v]^2): the budget of the energy
// equation. kinetic and thermal over the neutrals selected, gravitational
// pi G sum_a sum_b m_a m_b |z_a - z_b| over all neutrals, magnetic sum over the non-boundary
// ions of B^2/(2 mu0) m/rho_i.
struct LayerEnergy {
  double kinetic = 0, thermal = 0, gravitational = 0, magnetic = 0;
  double total() const { return kinetic + thermal + gravitational + magnetic; }
};

// A step that loses a quarter of the ions at once (a drift step too long for its RKL2
// stages) or whose implicit system is singular; advance_to retries it with half the step
// (rkl2 and implicit modes).
struct StepTooLong : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An ion leaving the layer: when, which, where, with the velocity it had (eq. 26) and the
// flux it took (tilde units: B~ z~).
struct BaredEvent {
  double t_tilde;
  long step;
  long id;
  double z_tilde;
  double v_tilde = 0.0;
  double flux_tilde = 0.0;
};

class SphSolver final : public Solver {
 public:
  explicit SphSolver(const Params& params);
  explicit SphSolver(const SphConfig& config);
  ~SphSolver() override;
  std::string name() const override { return "sph"; }
  void advance_to(double t_tilde) override;
  void check_reachable(double t_tilde) const override;  // sph_max_steps, predicted now
  double time() const override { return t_ * to_tilde_time_; }
  Profile profile() const override;  // cloud ions, z >= 0
  Diagnostics diagnostics() const override;
  // Every particle array (derived fields included) and the counters: a restart continues
  // bit for bit without recomputing anything.
  SolverState snapshot() const override;
  void restore(const SolverState& state) override;
  // Mid-run changes: the parameters whose mid-run column lists this solver.
  void update_parameters(const Params& params, const std::vector<std::string>& names) override;

  // One step with the step size of the criteria (or dt_max if smaller); returns dt (code).
  double step(double dt_max_code);

  const Neutrals& neutrals() const { return n_; }
  const Ions& ions() const { return i_; }
  ParticleTable neutral_table() const;
  ParticleTable ion_table() const;
  const std::vector<BaredEvent>& bared_events() const { return bared_; }
  long escaped() const { return escaped_; }
  long reflected() const { return reflected_; }  // closed edge: ions reflected at a surface
  const TimestepTerms& timestep_terms() const { return terms_; }
  const SphConfig& config() const { return cfg_; }
  long steps() const { return steps_; }
  long drift_stages() const;  // rkl2 mode: RKL2 stages, all steps
  long relax_steps() const { return relax_steps_; }
  double time_code() const { return t_; }

  // Conserved and watched quantities (code units).
  double neutral_mass() const;
  double flux_integral() const;   // sum_b m_b B_b / rho_i,b  (= int B dz over the ions)
  double flux_carried() const;    // sum_b Phi_b (exact by construction)
  double centre_of_mass() const;  // neutrals
  double central_density() const;  // neutral, at z = 0
  double central_field() const;    // ion B at z = 0
  // Energy equation: energies (all neutrals, or the cloud neutrals only for kinetic and
  // thermal), the time integral of sum_cloud m Omega (net cooling radiated, code units), and
  // the work the boundary neutrals' extrapolated accelerations and u do on the layer
  // (sum over boundary neutrals of m (v a_assigned - v a_forces) dt + m (du - du_forces)).
  LayerEnergy layer_energy(bool cloud_only = false) const;
  double radiated() const { return energy_->radiated(); }
  double boundary_work() const { return energy_->boundary_work(); }
  double temperature_of(double u) const;  // K

 private:
  // the ions' drift over a step, one stepper per sph_timestep (ion_stepper.hpp)
  class IonStepper;
  class ExplicitStepper;
  class Rkl2Stepper;
  class ImplicitStepper;

  // set-up (sph_setup.cpp)
  void set_up();
  void relax();

  // one evaluation of the state, the pipeline above (sph_state.cpp)
  void compute_state();  // sort, then all of the below
  void sort_species();
  void compute_neutral_density();
  void compute_ion_state();
  DriftInputs drift_inputs() const;  // eq. (24)/(23) settings of the drift
  void compute_neutral_forces();
  void compute_timestep_terms();
  void check_finite() const;

  // the closed edge (boundaries.cpp): boundary neutrals placed from the edge neutral, the
  // surfaces z_surface_ between the edge neutral and the first boundary neutral, cloud ions
  // beyond a surface reflected into the cloud (counted), the boundary neutrals' p / rho^2
  void place_boundary_neutrals();
  void confine_ions();
  void rebuild_mirror_ions();
  void mirror_boundary_drift();
  void closed_boundary_pressure();  // corrects n_.acc_pressure (after layer_gravity's sigma)
  // boundary ions (boundaries.cpp)
  void rebuild_boundary_ions();
  void extrapolate_boundary_field();
  // How boundary ion k is built, for rebuild_boundary_ions, extrapolate_boundary_field and
  // the implicit drift's Jacobian alike: z_k = z_edge + j spacing, spacing = z_edge - z_inner
  // (edge_pair) or +-h_edge / eta held (edge_volume), so dz_k follows `position` (the map of
  // those displacements); B_k = field_scale B_edge (envelope mode: B_k from rho_n at z_k
  // alone, field_scale 0)
  struct BoundaryRule {
    size_t edge = 0;
    double j = 0.0;
    double spacing = 0.0;   // signed, outward
    PositionMap position{};  // dz_k in the displacements of the edge ions
    bool envelope = false;
    double field_scale = 0.0;
  };
  BoundaryRule boundary_rule(size_t k) const;

  // the step (sph_step.cpp)
  // the step the stepper's criteria allow and its limiter
  double allowed_step(std::string* name) const;
  double start_step(double dt_max);  // the step's size and its guards
  // the neutrals: kick-drift-kick, opening half (u over dt too) and closing kick; the
  // paper's simple scheme
  void open_kick_drift(double dt);
  void close_kick(double dt);
  void euler_neutrals(double dt);
  void check_step_budget(double target, double t_tilde) const;  // sph_max_steps
  void predict_step_budget(double target, double t_tilde) const;  // from the step now
  void step_with_retries(double dt_cap);  // a StepTooLong step again at half the step
  void check_step_health();               // unstable or collapsing steps stop the run

  // diagnostics (sph_diagnostics.cpp)
  // one species' columns in code units, for neutral_table() and ion_table()
  struct TableColumns {
    const std::vector<double>&z, &rho, &B, &vd, &v, &mass, &h, &rho_i;
    const std::vector<std::uint8_t>& flag;
    const std::vector<long>& id;
  };
  ParticleTable table_in_tilde_units(const TableColumns& columns) const;
  std::string oscillation_message() const;  // the unstable-step stop, with its cause
  // the collapsing-step stop (dt_now under sph_min_dt_ratio of the first), with its cause
  std::string collapse_message(double dt_now, const std::string& limiter) const;
  long cloud_rank_from_edge(long id) const;  // 1 = outermost cloud ion; -1: not a cloud ion

  SphConfig cfg_;
  std::unique_ptr<IonStepper> stepper_;     // chosen by sph_timestep
  std::unique_ptr<Thermodynamics> energy_;  // isothermal or the energy equation (eq. 28)
  Neutrals n_;
  Ions i_;
  double t_ = 0.0, dt_prev_ = 0.0;
  long steps_ = 0;
  long relax_steps_ = 0;
  double dt_first_ = 0.0, rho_c_first_ = 0.0;
  double to_tilde_time_ = 1.0;
  TimestepTerms terms_;
  std::string limiter_;
  std::vector<BaredEvent> bared_;
  long escaped_ = 0;
  long entered_envelope_ = 0;
  double escaped_flux_ = 0.0;
  long reflected_ = 0;                 // closed edge: cloud ions reflected at a surface
  double z_surface_[2] = {0.0, 0.0};   // closed edge: the cloud's surfaces (lower, upper)
  double rho_floor_ = 0.0;
  // work space, allocated once
  std::vector<size_t> perm_;
  std::vector<char> keep_;
  std::vector<std::uint8_t> boundary_neutrals_;  // closed edge: 1 for a boundary neutral
  Ions padded_;
  size_t boundary_ions_per_side_ = 0;
  std::vector<double> scratch_;
  OscillationWatch oscillation_;  // growing step-to-step overshoot of B (unstable drift)
  long step_escaped_ = 0, step_ions_ = 0;  // escaped count and cloud ions at the step's start
  long rejected_steps_ = 0;                // steps retried with half the step
  double step_dt_ = 0.0;
  // The state a retried step starts again from (step_with_retries): saved before the step,
  // restored after a StepTooLong; its arrays keep their capacity (no allocation once sized).
  struct Checkpoint {
    Neutrals n;
    Ions i;
    long escaped = 0, entered_envelope = 0;
    size_t bared = 0;
    double escaped_flux = 0.0, radiated = 0.0, boundary_work = 0.0;
    long reflected = 0;
    double z_surface[2] = {0.0, 0.0};
    TimestepTerms terms;
    void save(const SphSolver& s);
    void restore(SphSolver& s) const;
  };
  Checkpoint checkpoint_;
};

}  // namespace adl::sph
