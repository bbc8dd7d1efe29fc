#pragma once
// Quasi-static ambipolar diffusion of the isothermal layer (Shu 1983),
// paper eqs. (16)-(19) in the Lagrangian coordinate s = sigma~ in [0, 1]:
//   d(B/rho)/dt = d/ds [ B^2 / (rho^{1/2} + eps rho^{-2}) dB/ds ]   (16)
//   B^2 + rho = 1 - s^2                                              (18)
//   dz/ds = 1/rho                                                     (17)
// Method: vertex-centred finite volumes for the flux-to-mass ratio
// Phi = B/rho (conservative), fluxes second order on a grid in x = z0/z_inf
// (initial height, s = tanh x), which resolves the surface layers where rho
// and B vanish; x(xi) is a smooth map of a uniform xi: uniform to x = 6,
// then smoothly coarser out to fd_zmax (numerics/grid_map.hpp), variable-step BDF2 in time, Newton with a
// tridiagonal Jacobian (Thomas algorithm). The surface s = 1 is a node with
// B = 0: with eps = 0 flux leaves through it, with eps > 0 the coefficient
// vanishes there and the flux is conserved.
#include <vector>

#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl {

struct FdConfig {
  double alpha0 = 1.0;
  double eps = 0.0;          // eps~ of eq. (15)
  int points = 2000;         // nodes from the mid-plane to zmax
  double zmax_zinf = 8.0;    // outer node, initial z / z_inf
  double dt_max = 0.02;      // largest time step, t~
  static FdConfig from(const Params& p);
};

class FdSolver final : public Solver {
 public:
  explicit FdSolver(const FdConfig& cfg);
  std::string name() const override { return "fd"; }
  void advance_to(double t_tilde) override;
  void check_reachable(double t_tilde) const override;
  double time() const override { return t_; }
  Profile profile() const override;
  Diagnostics diagnostics() const override;
  SolverState snapshot() const override;
  void restore(const SolverState& state) override;
  // Mid-run changes: the parameters whose mid-run column lists this solver.
  void update_parameters(const Params& params, const std::vector<std::string>& names) override;

  // Half-layer flux integral, int_0^inf B~ dz~ = int_0^1 Phi ds (discrete sum).
  double flux() const;
  // Flux through the surface s = 1 (negative when flux leaves), tilde units.
  double surface_flux() const;
  const FdConfig& config() const { return cfg_; }
  long newton_iterations() const { return newton_total_; }

 private:
  void step(double dt);
  void compute_B(const std::vector<double>& phi, std::vector<double>& B) const;
  double coefficient(double B, size_t i, double* dK_dB) const;  // K = B^2 / D(rho)

  FdConfig cfg_;
  size_t n_;                          // number of nodes (interior + mid-plane)
  double dxi_ = 0.0;                  // uniform spacing of the mapped coordinate
  std::vector<double> x_, dx_dxi_;    // x = z0 / z_inf and the map's derivative
  std::vector<double> z0_, s_, q_;    // initial z~, s, q = 1 - s^2 (= sech^2, exact)
  std::vector<double> ds_;            // s_{i+1} - s_i, i = 0..n-1 (last: to s = 1)
  std::vector<double> vol_;           // control volume in s
  std::vector<double> phi_, phi_prev_, B_;
  double t_ = 0.0, dt_prev_ = 0.0, dt_max_ = 0.0;
  long steps_ = 0, newton_total_ = 0;
  // Work space, allocated once.
  std::vector<double> rhs_, K_, dK_, dBdphi_, res_, phi_new_, B_new_;
  std::vector<double> lower_, diag_, upper_, work_;  // tridiagonal Newton system
};

}  // namespace adl
