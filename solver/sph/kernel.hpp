#pragma once
// M4 cubic spline kernel in one dimension (Monaghan & Lattanzio 1985), support 2h:
//   W(z, h) = (2/3) / h * w(|z| / h),
//   w(q) = 1 - 3/2 q^2 + 3/4 q^3  (0 <= q < 1),  1/4 (2 - q)^3  (1 <= q < 2),  0 beyond.
// The 1D normalisation 2/3 makes int W dz = 1. Pair terms use the symmetrised kernel of
// Hernquist & Katz (1989): W_ab = [W(z_ab, h_a) + W(z_ab, h_b)] / 2 (and its gradient).
#include <cstddef>
#include <cmath>

namespace adl::sph {

constexpr double kKernelNorm1D = 2.0 / 3.0;
constexpr double kKernelSupport = 2.0;  // in units of h

inline double kernel_w(double q) {
  if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
  if (q < 2.0) {
    const double s = 2.0 - q;
    return 0.25 * s * s * s;
  }
  return 0.0;
}

// dw/dq
inline double kernel_dw(double q) {
  if (q < 1.0) return -3.0 * q + 2.25 * q * q;
  if (q < 2.0) {
    const double s = 2.0 - q;
    return -0.75 * s * s;
  }
  return 0.0;
}

// w(q) and dw/dq at once (q >= 0; zero beyond 2)
inline void kernel_w_dw(double q, double& w, double& dw) {
  if (q < 1.0) {
    w = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    dw = -3.0 * q + 2.25 * q * q;
  } else if (q < 2.0) {
    const double t = 2.0 - q;
    w = 0.25 * t * t * t;
    dw = -0.75 * t * t;
  } else {
    w = dw = 0.0;
  }
}

// d2w/dq2
inline double kernel_d2w(double q) {
  if (q < 1.0) return -3.0 + 4.5 * q;
  return q < 2.0 ? 1.5 * (2.0 - q) : 0.0;
}

inline double kernel(double dz, double h) { return kKernelNorm1D / h * kernel_w(std::abs(dz) / h); }

// dW/dz evaluated at dz = z_a - z_b (the gradient with respect to z_a).
inline double kernel_gradient(double dz, double h) {
  const double g = kKernelNorm1D / (h * h) * kernel_dw(std::abs(dz) / h);
  return dz >= 0.0 ? g : -g;
}

// dW/dh at fixed dz (for the Newton iteration of the smoothing length).
inline double kernel_dh(double dz, double h) {
  const double q = std::abs(dz) / h;
  return -kKernelNorm1D / (h * h) * (kernel_w(q) + q * kernel_dw(q));
}

// Hernquist & Katz (1989) symmetrised kernel and gradient.
inline double kernel_sym(double dz, double ha, double hb) {
  return 0.5 * (kernel(dz, ha) + kernel(dz, hb));
}
inline double kernel_gradient_sym(double dz, double ha, double hb) {
  return 0.5 * (kernel_gradient(dz, ha) + kernel_gradient(dz, hb));
}

}  // namespace adl::sph
