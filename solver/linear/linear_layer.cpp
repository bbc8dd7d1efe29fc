// The eigenvalue with the largest real part and its eigenfunction (docs/linear.md).
#include "solver/linear/linear_layer.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <complex>
#include <stdexcept>

#include "solver/linear/layer_operator.hpp"

namespace adl::linear {

LayerModel LayerModel::from(const Params& p) {
  const TildeUnits u = p.tilde_units();
  LayerModel m;
  m.alpha0 = p.real("alpha0");
  m.tau = u.dyn_time / u.time;
  m.eps = u.eps_tilde;
  return m;
}

namespace {

using cd = std::complex<double>;

// The eigenvalue of C with the largest real part (of a conjugate pair, Im >= 0).
cd largest_eigenvalue(const Eigen::MatrixXd& C) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(C, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) throw std::runtime_error("linear: the eigensolver failed");
  const Eigen::VectorXcd ev = es.eigenvalues();
  cd best = ev(0);
  for (int i = 1; i < ev.size(); ++i)
    if (ev(i).real() > best.real() || (ev(i).real() == best.real() && ev(i).imag() > best.imag()))
      best = ev(i);
  return {best.real(), std::abs(best.imag())};
}

// Inverse iteration with the shift just off s: the eigenvector of C for s.
Eigen::VectorXcd eigenvector(const Eigen::MatrixXd& C, cd s) {
  const int n = int(C.rows());
  const cd shift = s + cd(1e-9 * (1 + std::abs(s)), 0);
  Eigen::MatrixXcd A = C.cast<cd>();
  A.diagonal().array() -= shift;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
  Eigen::VectorXcd x = Eigen::VectorXcd::Ones(n);
  for (int it = 0; it < 3; ++it) {
    x = lu.solve(x);
    x /= x.norm();
  }
  return x;
}

}  // namespace

std::complex<double> leading_eigenvalue(const LayerModel& m, double k, Parity parity, Flux flux,
                                        const LinearOptions& o) {
  check_inputs(m, k, o);
  const LayerGrid g = make_grid(m, o);
  return largest_eigenvalue(layer_operator(m, g, k, parity, flux, o));
}

double growth_rate(const LayerModel& m, double k, Parity parity, Flux flux, const LinearOptions& o) {
  return leading_eigenvalue(m, k, parity, flux, o).real();
}

Mode fastest_mode(const LayerModel& m, double k, Parity parity, Flux flux, const LinearOptions& o) {
  check_inputs(m, k, o);
  const LayerGrid g = make_grid(m, o);
  const Eigen::MatrixXd C = layer_operator(m, g, k, parity, flux, o);
  const cd s = largest_eigenvalue(C);
  const Eigen::VectorXcd x = eigenvector(C, s);
  // drho = rho0 r, phase turned so that its largest value is real and positive
  Eigen::VectorXcd drho(g.n);
  for (int j = 0; j < g.n; ++j) drho(j) = equilibrium(m, g.zc[j]).rho * x(j);
  Eigen::Index jmax = 0;
  drho.cwiseAbs().maxCoeff(&jmax);
  drho *= std::abs(drho(jmax)) > 0 ? 1.0 / drho(jmax) : cd(1.0);
  Mode mode{s.real(), s.imag(), g.zc, {}};
  for (int j = 0; j < g.n; ++j) mode.drho.push_back(drho(j).real());
  return mode;
}

}  // namespace adl::linear
