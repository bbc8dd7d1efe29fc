#pragma once
// Two-fluid SPH of the self-gravitating magnetised layer in two dimensions (x, z): the
// paper's section 3 with a direction along the layer (physics2d.md). Periodic in x, open in
// z; B = B(x, z) y-hat carried by ion particles (particles2d.hpp). Layer units inside
// (sph2d_config.hpp), tilde units at the interface.
// One evaluation of the state (compute_state, sph2d_state.cpp):
//   cell lists -> neutral density and h (grad-h SPH, Springel & Hernquist 2002)
//   -> ion field B = sum Phi W and h -> neutral density, volume sum and velocity at the
//   ions -> magnetic pressure force on the ions, -grad B^2, pairwise antisymmetric
//   -> drift v_d = tau f / (2 rho rho_i') (eq. 24 in vector form) -> the force handed to
//   the neutrals around each ion (drag = Lorentz force; momentum exact)
//   (less the envelope's magnetic pressure on the surface)
//   -> neutral pressure (less the envelope's gas pressure on the surface) and viscosity
//   -> self-gravity, periodic in x and isolated in z (slab_gravity.hpp).
// One step (sph2d_step.cpp): kick-drift-kick of the neutrals; the ions move with
// v_i = v_n + v_d (eq. 26); ions without neutral neighbours (bared) leave the layer.
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "solver/core/solver.hpp"
#include "solver/sph2d/cell_grid.hpp"
#include "solver/sph2d/particles2d.hpp"
#include "solver/sph2d/sph2d_config.hpp"

namespace adl::sph2d {

class SlabGravity;
class ImplicitDrift2d;

class Sph2dSolver final : public Solver {
 public:
  explicit Sph2dSolver(const Params& params);
  explicit Sph2dSolver(const Sph2dConfig& config);
  ~Sph2dSolver() override;
  std::string name() const override { return "sph2d"; }
  void advance_to(double t_tilde) override;
  void check_reachable(double t_tilde) const override;
  double time() const override { return t_ * cfg_.tau; }
  Profile profile() const override;  // averaged over x, z >= 0 (both halves folded)
  Diagnostics diagnostics() const override;
  SolverState snapshot() const override;
  void restore(const SolverState& state) override;

  double step(double dt_max);  // one step (layer units), returns dt

  // Fourier amplitude of mode n (k = 2 pi n / L_x) of the neutrals: even, the relative
  // surface density 2 |sum m e^{-ikx}| / sum m; odd, the displacement 2 |sum m z e^{-ikx}| /
  // sum m / z_inf.
  double mode_amplitude(int n, Parity parity) const;
  // Variance over x of the column density in n_bins columns, relative to its mean squared.
  double column_variance(int n_bins) const;

  const Neutrals2d& neutrals() const { return n_; }
  const Ions2d& ions() const { return i_; }
  const Sph2dConfig& config() const { return cfg_; }
  long steps() const { return steps_; }
  long drift_iterations() const { return drift_iterations_; }  // CG iterations, all steps
  double time_dyn() const { return t_; }
  double neutral_mass() const;
  double flux_carried() const;
  double flux_escaped() const { return flux_escaped_; }
  long ions_escaped() const { return ions_escaped_; }
  double momentum_x() const;
  double momentum_z() const;
  double max_speed() const;  // neutrals, layer units

 private:
  // set-up (sph2d_setup.cpp)
  void place_lattice();
  void relax();
  void perturb();
  // one evaluation (sph2d_state.cpp, sph2d_forces.cpp)
  void compute_state();
  void build_grids();
  void rebuild_grids(double cell);
  void neutral_density();
  void ion_field();
  void ion_neutral_sums();
  template <class F>
  void for_each_neutral_of_ion(size_t a, F&& f) const;
  void magnetic_force_and_drift();
  void neutral_forces();
  void gravity();
  void sum_accelerations();
  // the step (sph2d_step.cpp)
  double allowed_step(std::string* limiter) const;
  void remove_bared_ions();
  void move_ions(double dt);
  void check_finite() const;

  Sph2dConfig cfg_;
  Neutrals2d n_;
  Ions2d i_;
  CellGrid grid_n_, grid_i_;
  double grid_cell_ = 1.0;  // the cell lists' cell size (build_grids)
  std::unique_ptr<SlabGravity> gravity_;
  std::unique_ptr<ImplicitDrift2d> implicit_;  // null: the explicit drift step
  std::vector<double> drift_k_, step_dx_, step_dz_;  // the implicit step's work arrays
  // each ion's neutral neighbours and their weights (m/rho) W(r, h_ion): CSR
  std::vector<size_t> nb_start_, nb_index_;
  std::vector<double> nb_weight_;
  std::vector<size_t> nb_count_;
  double t_ = 0.0;  // layer units (t_dyn)
  long steps_ = 0;
  double dt_last_ = 0.0;
  std::string limiter_;
  double p_surface_ = 0.0;   // the envelope's gas pressure rho at the cut
  double pb_surface_ = 0.0;  // and its magnetic pressure B^2 (held: the 1D envelope field)
  double flux_initial_ = 0.0, flux_escaped_ = 0.0;
  long ions_escaped_ = 0;
  long drift_iterations_ = 0;
  double damping_ = 0.0;  // relaxation: velocity damping rate (1/t_dyn), 0 in the run
};

}  // namespace adl::sph2d
