#pragma once
// The neutrals' thermodynamics of SphSolver, chosen once at construction (energy_equation):
//  - isothermal: p = a^2 rho (the paper);
//  - energy equation (eq. 28): u per neutral, p = (gamma - 1) rho u in the symmetric SPH form
//    with du/dt, the net cooling of thermal.hpp implicit per particle (the pieces in
//    energy.hpp); boundary neutrals take u of the outermost cloud neutral, and the work of
//    their assigned accelerations and u is booked.
// The solver calls the same hooks in either case; the isothermal ones do nothing beyond the
// pressure and the sound speeds.
#include <cstddef>
#include <memory>
#include <vector>

#include "solver/core/solver.hpp"
#include "solver/sph/particles.hpp"

namespace adl::sph {

struct SphConfig;
struct ParticleTable;
class SphSolver;

class Thermodynamics {
 public:
  static std::unique_ptr<Thermodynamics> make(const SphConfig& c);  // by c.energy
  virtual ~Thermodynamics() = default;

  // set-up: u of the isothermal start (p = a^2 rho); u x factor after the relaxation (tests)
  virtual void initialise(Neutrals&, const SphConfig&) const {}
  virtual void scale_energy(Neutrals&, double /*factor*/) const {}

  // one evaluation (compute_state): the boundary neutrals' u after the sort; the pressure +
  // viscosity accelerations (n.acc_pressure) and the sound speed per neutral; then the sound
  // speed at the ions, for h/c_ms
  virtual void set_boundary(Neutrals&) {}
  virtual void pressure(Neutrals& n, const SphConfig& c) = 0;
  virtual void sound_speed_at_ions(const std::vector<double>& z_ions, const Neutrals& n,
                                   const SphConfig& c) = 0;
  const std::vector<double>& sound_speed() const { return c_; }            // per neutral
  const std::vector<double>& ion_sound_speed() const { return c_ions_; }   // per ion

  // one step (SphSolver::step): the boundary work's start and end (kdk: kick-drift-kick
  // neutrals), u over dt at the rates of the step's start
  virtual void begin_step(const Neutrals&) {}
  virtual void advance(Neutrals&, const SphConfig&, double /*dt*/) {}
  virtual void end_step(const Neutrals&, double /*dt*/, bool /*kdk*/) {}

  // u of neutral k (isothermal: a^2 / (gamma - 1)), for the layer's thermal energy
  virtual double specific_energy(const Neutrals& n, size_t k, const SphConfig& c) const = 0;
  // the time integral of sum m Omega and the boundary work (code units); set back by a
  // retried step
  double radiated() const { return radiated_; }
  double boundary_work() const { return boundary_work_; }
  void set_books(double radiated, double boundary_work) {
    radiated_ = radiated, boundary_work_ = boundary_work;
  }

  // outputs: the thermal columns of the profile and the neutral table, the energy values of
  // the diagnostics
  virtual void add_profile_fields(const SphSolver&, Profile&) const {}
  virtual void add_table_fields(const SphSolver&, ParticleTable&) const {}
  virtual void add_diagnostics(const SphSolver&, Diagnostics&) const {}

  // snapshot: u, du/dt, the boundary's force accelerations and the books
  virtual void save(const Neutrals&, SolverState&) const {}
  virtual void restore(const SolverState&, Neutrals&) {}

 protected:
  std::vector<double> c_, c_ions_;  // sound speeds at the neutrals and at the ions
  double radiated_ = 0.0, boundary_work_ = 0.0;
};

}  // namespace adl::sph
