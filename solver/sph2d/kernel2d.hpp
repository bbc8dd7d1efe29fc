#pragma once
// The M4 cubic spline in two dimensions (Monaghan & Lattanzio 1985), support 2h:
//   W(r, h) = 10 / (7 pi h^2) w(r / h), with w of solver/sph/kernel.hpp (the 1D solver's shape).
#include <cmath>

#include "solver/sph/kernel.hpp"

namespace adl::sph2d {

constexpr double kNorm2D = 10.0 / (7.0 * 3.14159265358979323846);

inline double kernel2d(double r, double h) {
  return kNorm2D / (h * h) * sph::kernel_w(r / h);
}

// W, F = (1/r) dW/dr (so grad_a W = F (r_a - r_b)) and dW/dh, at once; r >= 0.
struct KernelTerms {
  double w, f, dwdh;
};
inline KernelTerms kernel2d_terms(double r, double h) {
  const double inv_h = 1.0 / h, q = r * inv_h;
  double w, dw;
  sph::kernel_w_dw(q, w, dw);
  const double norm = kNorm2D * inv_h * inv_h;
  KernelTerms t;
  t.w = norm * w;
  t.f = r > 0.0 ? norm * inv_h * dw / r : 0.0;
  t.dwdh = -norm * inv_h * (2.0 * w + q * dw);  // d/dh [h^-2 w(r/h)]
  return t;
}

}  // namespace adl::sph2d
