#include "solver/sph2d/implicit_drift2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/sph2d/kernel2d.hpp"
#include "solver/sph2d/magnetic_pressure.hpp"

namespace adl::sph2d {

namespace {

// F = (1/r) dW/dr and dF/dr of the 2D kernel at r > 0.
void kernel_f_df(double r, double h, double& f, double& df) {
  const double inv_h = 1.0 / h, q = r * inv_h;
  if (q >= 2.0) {
    f = df = 0.0;
    return;
  }
  double w, dw;
  sph::kernel_w_dw(q, w, dw);
  const double norm = kNorm2D * inv_h * inv_h * inv_h;  // dW/dr = norm dw(q)
  f = norm * dw / r;
  df = norm * (sph::kernel_d2w(q) * inv_h - dw / r) / r;
}

}  // namespace

void ImplicitDrift2d::assemble(const Ions2d& ions, const CellGrid& grid,
                               const std::vector<double>& k, double p_surface, double dt) {
  const size_t n = ions.size();
  triplets_.clear();
  auto weight = [&](size_t b) { return magnetic_pair_weight(ions.B[b], ions.omega[b], p_surface); };
  for (size_t a = 0; a < n; ++a) {
    const int ra = int(2 * a);
    if (!(k[a] > 0.0)) {  // held: dr = dt u
      triplets_.emplace_back(ra, ra, 1.0);
      triplets_.emplace_back(ra + 1, ra + 1, 1.0);
      continue;
    }
    const double ha = ions.h[a], wa = std::max(0.0, weight(a)), phi_a = ions.flux[a];
    double dxx = 1.0 / k[a], dxz = 0.0, dzz = 1.0 / k[a];
    grid.for_each_near(ions.x[a], ions.z[a], ha, true,
                       [&](size_t b, double rx, double rz, double r2) {
      if (r2 <= 0.0) return;
      const double r = std::sqrt(r2), wb = std::max(0.0, weight(b));
      double fa, dfa, fb, dfb;
      kernel_f_df(r, ha, fa, dfa);
      kernel_f_df(r, ions.h[b], fb, dfb);
      // the pair's radial stiffness w W''; its transverse part (w W'/r < 0) is left out,
      // so every pair's block, and H, is positive semi-definite
      const double radial = std::max(0.0, wa * (fa + r * dfa) + wb * (fb + r * dfb));
      const double c = dt * phi_a * ions.flux[b] * radial / r2;
      const double mxx = c * rx * rx, mxz = c * rx * rz, mzz = c * rz * rz;
      dxx += mxx, dxz += mxz, dzz += mzz;
      if (!(k[b] > 0.0)) return;
      const int rb = int(2 * b);
      triplets_.emplace_back(ra, rb, -mxx);
      triplets_.emplace_back(ra, rb + 1, -mxz);
      triplets_.emplace_back(ra + 1, rb, -mxz);
      triplets_.emplace_back(ra + 1, rb + 1, -mzz);
    });
    triplets_.emplace_back(ra, ra, dxx);
    triplets_.emplace_back(ra, ra + 1, dxz);
    triplets_.emplace_back(ra + 1, ra, dxz);
    triplets_.emplace_back(ra + 1, ra + 1, dzz);
  }
  a_.resize(long(2 * n), long(2 * n));
  a_.setFromTriplets(triplets_.begin(), triplets_.end());
}

ImplicitDriftSolve ImplicitDrift2d::solve(const Ions2d& ions, const CellGrid& grid,
                                          const std::vector<double>& k, double p_surface,
                                          double dt, int threads, std::vector<double>& dx,
                                          std::vector<double>& dz) {
  const size_t n = ions.size();
  ImplicitDriftSolve out;
  if (n == 0) return out;
  assemble(ions, grid, k, p_surface, dt);
  rhs_.resize(long(2 * n));
  guess_.resize(long(2 * n));
  for (size_t a = 0; a < n; ++a) {
    const double scale = k[a] > 0.0 ? 1.0 / k[a] : 1.0;
    guess_[long(2 * a)] = dx[a];
    guess_[long(2 * a + 1)] = dz[a];
    rhs_[long(2 * a)] = scale * dx[a];
    rhs_[long(2 * a + 1)] = scale * dz[a];
  }
  Eigen::setNbThreads(threads);  // (else OpenMP's default: every core, spinning when loaded)
  cg_.setTolerance(kTolerance);
  cg_.setMaxIterations(kMaxIterations);
  cg_.compute(a_);
  solution_ = cg_.solveWithGuess(rhs_, guess_);
  out.iterations = int(cg_.iterations());
  out.residual = cg_.error();
  if (cg_.info() != Eigen::Success || !std::isfinite(out.residual))
    throw std::runtime_error("sph2d: the implicit drift's conjugate gradients did not converge (" +
                             std::to_string(out.iterations) + " iterations, relative residual " +
                             std::to_string(out.residual) +
                             "); try sph2d_drift_step = explicit or a smaller sph2d_courant");
  for (size_t a = 0; a < n; ++a) {
    dx[a] = solution_[long(2 * a)];
    dz[a] = solution_[long(2 * a + 1)];
  }
  return out;
}

}  // namespace adl::sph2d
