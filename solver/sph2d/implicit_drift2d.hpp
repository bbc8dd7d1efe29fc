#pragma once
// Linearly implicit ion drift of the 2D layer (sph2d_drift_step = implicit).
// The ions move at dr/dt = u(r) = v_n + v_d(r) (eq. 26); v_d = k F, F the magnetic pressure
// force of sph2d_forces.cpp, is a nonlinear diffusion of B, stiff at the inter-ion scale.
// A step is linearised backward Euler, (I - dt J) dr = dt u, with J the drift's Jacobian
// with the pair weights w = (B^2 - P_s) / (Omega B^2), the ions' h and k = tau B / (2 Phi
// rho_n rho_i') held:
//   dF_a = -Phi_a sum_b Phi_b M_ab (dr_a - dr_b),   M_ab = g I + g' r r^T / r,
//   g(r) = w_a F(r, h_a) + w_b F(r, h_b),   F = (1/r) dW/dr,
// so J = -K H with H symmetric (the Hessian of the pairs' magnetic potential). H is kept
// positive semi-definite for a stable implicit step: each pair keeps only its radial
// stiffness w W'' where positive, with w >= 0 (the transverse part w W'/r and the
// surface's w < 0 are left out), and the scaled system
// K^-1 + dt H symmetric positive definite, solved by conjugate gradients (Eigen) from the
// explicit displacement. The step is consistent for any J (first order in dt); J holds the
// stiff part, the field's response to the ions' spacing; what it leaves out (dw, dk, dh)
// varies on the layer's scale. The 1D solver's banded version: solver/sph/implicit_drift.hpp.
#include <vector>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include "solver/sph2d/cell_grid.hpp"
#include "solver/sph2d/particles2d.hpp"

namespace adl::sph2d {

struct ImplicitDriftSolve {
  int iterations = 0;
  double residual = 0.0;  // relative, of the scaled system
};

class ImplicitDrift2d {
 public:
  // dx, dz: in, the explicit displacement dt u of each ion; out, the implicit one.
  // k: each ion's drift coefficient (v_d = k F; <= 0 where the ion does not drift).
  // p_surface: the envelope's magnetic pressure P_s of the pair weights; threads: Eigen's
  // (each row's product is one thread's sum: the result does not depend on it).
  ImplicitDriftSolve solve(const Ions2d& ions, const CellGrid& grid, const std::vector<double>& k,
                           double p_surface, double dt, int threads, std::vector<double>& dx,
                           std::vector<double>& dz);

  static constexpr double kTolerance = 1e-9;  // CG's relative residual
  static constexpr int kMaxIterations = 500;

 private:
  void assemble(const Ions2d& ions, const CellGrid& grid, const std::vector<double>& k,
                double p_surface, double dt);

  using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  std::vector<Eigen::Triplet<double>> triplets_;
  Matrix a_;
  Eigen::VectorXd rhs_, guess_, solution_;
  Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper> cg_;
};

}  // namespace adl::sph2d
