#pragma once
// The z grid and the equilibrium of the linear theory (docs/linear.md, "Discretisation").
// Staggered: the scalars (drho/rho0, u, dB/B0, dPhi) at the n cell centres zc, the
// vertical velocity w at the faces zf (zf[0] = 0, zf[n] = Z). The map z = L sinh(A zeta),
// zeta uniform in [0, 1], A = asinh(Z / L), keeps the cells near the mid-plane fine.
#include <vector>

#include "solver/linear/linear_layer.hpp"

namespace adl::linear {

struct LayerGrid {
  int n = 0;
  std::vector<double> zf;  // n + 1 faces
  std::vector<double> zc;  // n centres (images of the zeta mid-points)
  std::vector<double> dc;  // n cell widths zf[j+1] - zf[j]
  std::vector<double> hf;  // n faces 0..n-1: zc[j] - zc[j-1], hf[0] = 2 zc[0] (mirror cell)
};
LayerGrid make_grid(const LayerModel& m, const LinearOptions& o);

// The equilibrium at one height: rho0 = sech^2(z/z_inf)/(1+alpha0), B0 = sqrt(alpha0 rho0),
// dlnrho = rho0'/rho0 = -(2/z_inf) tanh(z/z_inf), and the drift coefficient of
// v_d = -D(rho) grad(B^2): D = 1/(2 rho q), q = rho^(1/2) + eps rho^(-2), with dD/drho.
struct Equilibrium {
  double rho, B, dlnrho, D, dD;
};
Equilibrium equilibrium(const LayerModel& m, double z);

// Throws std::invalid_argument naming the bad value (model, options, k).
void check_inputs(const LayerModel& m, double k, const LinearOptions& o);

}  // namespace adl::linear
