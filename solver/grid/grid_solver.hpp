#pragma once
// Dynamic ambipolar diffusion of the isothermal layer: the equations the SPH solves,
// with neutral inertia kept (paper eqs. 10, 12, 13; ion law eq. 2 with eps').
// Lagrangian coordinate s = sigma~, tilde units of eq. (15); time t~ (ambipolar unit)
// and the dynamical time tau = t~ / r, r = t_dyn / t_amb (about 0.16 for the paper):
//   d^2 z / dt~^2 = (1/r^2) [ -2 s - d/ds (rho + B^2 + Q) ]        (13)
//   dz/ds = 1/rho                                                   (12)
//   d(B/rho)/dt~ = d/ds [ B^2 / (rho^{1/2} + eps rho^{-2}) dB/ds ]   (10), (16)
// Staggered finite volumes on the quasi-static solver's node set (GridMap, x = z0/z_inf):
// rho, Phi = B/rho, P = rho + B^2 at nodes (each owns the mass between the mid-points of
// its intervals), positions z and velocities v at those mid-points (faces). The face
// momentum uses the centred pressure difference over the node interval, which makes the
// discrete initial state of eqs. (20)-(21) an exact equilibrium. Time: variable-step BDF2
// for (z, v, Phi) all implicit; Newton with a colour-grouped finite-difference Jacobian
// (band half-width 3) and a banded LU. Q is an artificial viscosity (quadratic in
// compression, optional linear term) that vanishes as the grid is refined.
// Outer edges: Surface (B = 0, P = 0 at s = 1 as in the quasi-static solver),
// Truncated (node at the mass coordinate of z0 = edge_zinf z_inf holding the initial
// rho, B and total pressure: flux leaves through it) or Closed (the same cut, a free
// surface held by the envelope's weight P = 1 - s_edge^2, eq. 11, with no flux through it:
// dB/ds = 0 there, so v_d = 0, eq. 19, and the field beyond is the cloud's edge field).
#include <string>
#include <vector>

#include "solver/numerics/banded_lu.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl {

enum class GridEdge { Surface, Truncated, Closed };

struct GridConfig {
  double alpha0 = 1.0;
  double eps = 0.0;             // eps~ of eq. (15)
  int points = 2000;            // nodes from the mid-plane to the edge
  GridEdge edge = GridEdge::Surface;
  double zmax_zinf = 11.0;      // Surface: outermost node, initial z / z_inf
  double edge_zinf = 4.5;       // Truncated, Closed: the cut, initial z / z_inf
  double dt_max = 0.005;        // largest step, t~
  double viscosity = 1.0;       // quadratic artificial viscosity Q = c rho dv^2 (compression)
  double viscosity_linear = 0.0;  // linear (bulk) artificial viscosity Q = -c rho a dv
  bool drift = true;            // ambipolar drift on
  double time_ratio = 0.16;     // r = t_dyn / t_amb (after grid_time_ratio_scale)
  double initial_kick = 0.0;    // initial v = kick * s (dynamical units), for tests
  static GridConfig from(const Params& p);
};

class GridSolver final : public Solver {
 public:
  explicit GridSolver(const GridConfig& cfg);
  std::string name() const override { return "grid"; }
  void advance_to(double t_tilde) override;
  void check_reachable(double t_tilde) const override;
  double time() const override { return t_; }
  Profile profile() const override;
  Diagnostics diagnostics() const override;
  SolverState snapshot() const override;
  void restore(const SolverState& state) override;
  // Mid-run changes: the parameters whose mid-run column lists this solver.
  void update_parameters(const Params& params, const std::vector<std::string>& names) override;

  // Half-layer flux int_0 B dz = sum Phi_i vol_i (Closed: constant to round-off).
  double flux() const;
  // Total energy of the half layer per unit area, in units of a^2 sigma_inf (dynamical
  // units): sum over faces of m v^2/2 + 2 s z m (gravity), over nodes of
  // vol (ln rho + B^2/rho) (isothermal free energy + magnetic), plus P_edge z_edge
  // (work against the held edge pressure). Conserved by the semi-discrete equations
  // without drift and viscosity.
  double energy() const;
  double kinetic_energy() const;
  const GridConfig& config() const { return cfg_; }
  long newton_iterations() const { return newton_total_; }
  long steps() const { return steps_; }
  // Largest |z - z_initial| over the faces (held-state test).
  double max_displacement() const;

 private:
  // Residual of the BDF2 step for the interleaved unknowns u = (Phi_0, z_0, Phi_1, z_1, ..)
  // (z_i: face between node i and i+1); false if a cell is inverted.
  bool residual(const std::vector<double>& u, std::vector<double>& R);
  bool build_jacobian();  // false if a perturbation inverts a cell
  void step(double dt, bool end_of_interval);
  double cell_width(const std::vector<double>& u, size_t i) const;
  void set_edge_coefficient();  // K at the edge node from drift, eps and the held state

  GridConfig cfg_;
  size_t n_;                       // nodes 0..n-1; node n is the edge (held or surface)
  double r2_;                      // (t_dyn / t_amb)^2
  std::vector<double> s_, q_, ds_, vol_, s_face_;
  double rho_edge_, B_edge_, P_edge_, K_edge_;  // edge node values (Surface: all zero)
  std::vector<double> z_, v_, phi_;             // faces: z, v = dz/dt~; nodes: Phi
  std::vector<double> z_prev_, v_prev_, phi_prev_, z_initial_;
  double t_ = 0.0, dt_prev_ = 0.0;
  long steps_ = 0, newton_total_ = 0;
  int last_iterations_ = 0;        // Newton iterations of the last successful step
  bool history_valid_ = false;     // the previous state may enter BDF2
  // Current step's BDF2 data.
  double c0_ = 1.0, dt_ = 0.0;
  std::vector<double> rhs_z_, rhs_v_, rhs_phi_;
  // Work space, allocated once.
  std::vector<double> u_, u_pert_, R_, R_pert_, delta_;
  std::vector<double> rho_w_, B_w_, P_w_, K_w_, vel_w_, Q_w_;
  BandedMatrix jac_;
};

}  // namespace adl
