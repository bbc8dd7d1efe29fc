#pragma once
// The linearised equations as a matrix: s x = C x, x = (r, u, b, w) with
// r = drho/rho0, u = -i dv_x, b = dB/B0 at the cell centres and w = dv_z at the faces
// (docs/linear.md, eqs. L1-L6). Real, since u carries the factor i of the x-derivative.
#include <Eigen/Dense>

#include "solver/linear/layer_grid.hpp"

namespace adl::linear {

// Where each unknown sits in x. b is left out when alpha0 = 0 (no field). w lives on the
// faces 1..n-1 (even: w(0) = 0) or 0..n-1 (odd); w(Z) = 0 at the lid.
struct Layout {
  int n = 0;
  bool field = false;
  int first_face = 1;  // 1 even, 0 odd
  int r(int j) const { return j; }
  int u(int j) const { return n + j; }
  int b(int j) const { return 2 * n + j; }
  int w(int f) const { return (field ? 3 : 2) * n + f - first_face; }
  bool has_w(int f) const { return f >= first_face && f < n; }
  int size() const { return (field ? 3 : 2) * n + n - first_face; }
};
Layout make_layout(const LayerModel& m, int n, Parity parity);

// The perturbed potential at the centres from r (eq. L5, the isolated Green's function
// -(1/k) exp(-k|z - z'|) with its mirror image for the parity): phi = G r.
Eigen::MatrixXd gravity_matrix(const LayerModel& m, const LayerGrid& g, double k, Parity parity);

// C of s x = C x (the inertia tau^2 divided out).
Eigen::MatrixXd layer_operator(const LayerModel& m, const LayerGrid& g, double k, Parity parity,
                               Flux flux, const LinearOptions& o);

}  // namespace adl::linear
