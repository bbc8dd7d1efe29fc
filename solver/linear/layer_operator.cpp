#include "solver/linear/layer_operator.hpp"

#include <cmath>

namespace adl::linear {

Layout make_layout(const LayerModel& m, int n, Parity parity) {
  Layout l;
  l.n = n;
  l.field = m.alpha0 > 0;
  l.first_face = parity == Parity::Even ? 1 : 0;
  return l;
}

Eigen::MatrixXd gravity_matrix(const LayerModel& m, const LayerGrid& g, double k, Parity parity) {
  const int n = g.n;
  const double mirror = parity == Parity::Even ? 1.0 : -1.0;
  Eigen::MatrixXd G(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double zi = g.zc[i], zj = g.zc[j];
      // the cell's own kernel exactly (it has the kink), the others at their centres
      const double direct =
          i == j ? ((1 - std::exp(-k * (zi - g.zf[j]))) + (1 - std::exp(-k * (g.zf[j + 1] - zi)))) / k
                 : std::exp(-k * std::abs(zi - zj)) * g.dc[j];
      const double image = mirror * std::exp(-k * (zi + zj)) * g.dc[j];
      G(i, j) = -(direct + image) / k * equilibrium(m, zj).rho;  // drho = rho0 r
    }
  }
  return G;
}

namespace {

// Value of a centre unknown at index j, mirrored at j = -1 for the parity.
struct Neighbour {
  int j;
  double sign;
};
Neighbour centre(int j, Parity parity) {
  if (j >= 0) return {j, 1.0};
  return {0, parity == Parity::Even ? 1.0 : -1.0};
}

// Linear interpolation weights of centres f-1 and f at face f.
struct FaceWeights {
  Neighbour lo, hi;
  double wlo, whi;
};
FaceWeights face_weights(const LayerGrid& g, int f, Parity parity) {
  const double zlo = f == 0 ? -g.zc[0] : g.zc[f - 1];
  const double t = (g.zf[f] - zlo) / (g.zc[f] - zlo);
  return {centre(f - 1, parity), {f, 1.0}, 1.0 - t, t};
}

// Eq. L1 (continuity) and the flux-frozen part of eq. L4 (induction): the divergence of
// q0 w over a cell, divided by q0 at the centre (q0 = rho0 or B0).
void add_divergence(Eigen::MatrixXd& C, int row, int j, const Layout& l, const LayerGrid& g,
                    double qc, double q_lo, double q_hi) {
  if (l.has_w(j + 1)) C(row, l.w(j + 1)) -= q_hi / (g.dc[j] * qc);
  if (l.has_w(j)) C(row, l.w(j)) += q_lo / (g.dc[j] * qc);
}

void add_centre_rows(Eigen::MatrixXd& C, const LayerModel& m, const LayerGrid& g, double k,
                     const Layout& l, const Eigen::MatrixXd& G) {
  const double t2 = m.tau * m.tau;
  for (int j = 0; j < g.n; ++j) {
    const Equilibrium c = equilibrium(m, g.zc[j]);
    const Equilibrium lo = equilibrium(m, g.zf[j]), hi = equilibrium(m, g.zf[j + 1]);
    C(l.r(j), l.u(j)) += k;  // L1: s r = k u - (rho0 w)'/rho0
    add_divergence(C, l.r(j), j, l, g, c.rho, lo.rho, hi.rho);
    // L2: tau^2 s u = -k (phi + r + 2 alpha0 b)
    for (int i = 0; i < g.n; ++i) C(l.u(j), l.r(i)) -= k * G(j, i) / t2;
    C(l.u(j), l.r(j)) -= k / t2;
    if (!l.field) continue;
    C(l.u(j), l.b(j)) -= 2 * m.alpha0 * k / t2;
    C(l.b(j), l.u(j)) += k;  // L4 frozen: s b = k u - (B0 w)'/B0
    add_divergence(C, l.b(j), j, l, g, c.B, lo.B, hi.B);
  }
}

// L3: tau^2 s w = -phi' - Q' - (rho0'/rho0) alpha0 (2 b - r), Q = r + 2 alpha0 b, at face f.
void add_face_rows(Eigen::MatrixXd& C, const LayerModel& m, const LayerGrid& g, const Layout& l,
                   Parity parity, const Eigen::MatrixXd& G) {
  const double t2 = m.tau * m.tau;
  const double a = m.alpha0;
  for (int f = l.first_face; f < g.n; ++f) {
    const int row = l.w(f);
    const FaceWeights fw = face_weights(g, f, parity);
    const double h = g.hf[f];
    const double dl = equilibrium(m, g.zf[f]).dlnrho;
    // the gradient parts: (X_f - X_{f-1}) / h for X = phi + r + 2 alpha0 b
    auto add_gradient = [&](Neighbour nb, double sgn) {
      const double c = sgn * nb.sign / (h * t2);
      for (int i = 0; i < g.n; ++i) C(row, l.r(i)) -= c * G(nb.j, i);
      C(row, l.r(nb.j)) -= c;
      if (l.field) C(row, l.b(nb.j)) -= 2 * a * c;
    };
    add_gradient(fw.hi, 1.0);
    add_gradient(fw.lo, -1.0);
    if (!l.field) continue;
    // the buoyancy part, with r and b interpolated to the face
    for (auto [nb, wt] : {std::pair{fw.lo, fw.wlo}, std::pair{fw.hi, fw.whi}}) {
      C(row, l.b(nb.j)) -= dl * a * 2 * wt * nb.sign / t2;
      C(row, l.r(nb.j)) += dl * a * wt * nb.sign / t2;
    }
  }
}

}  // namespace

void add_drift_rows(Eigen::MatrixXd& C, const LayerModel& m, const LayerGrid& g, double k,
                    const Layout& l, Parity parity, const LinearOptions& o);

Eigen::MatrixXd layer_operator(const LayerModel& m, const LayerGrid& g, double k, Parity parity,
                               Flux flux, const LinearOptions& o) {
  const Layout l = make_layout(m, g.n, parity);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(l.size(), l.size());
  const Eigen::MatrixXd G = gravity_matrix(m, g, k, parity);
  add_centre_rows(C, m, g, k, l, G);
  add_face_rows(C, m, g, l, parity, G);
  if (flux == Flux::Drift && l.field) add_drift_rows(C, m, g, k, l, parity, o);
  return C;
}

}  // namespace adl::linear
