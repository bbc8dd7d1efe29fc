#pragma once
// Small pure functions of the isothermal magnetised layer in tilde units
// (Shu 1983; paper eqs. 15-21, eps' misprint corrected as in physics.md).
#include <cmath>

namespace adl::layer {

// Drift denominator rho~^{1/2} + eps~ rho~^{-2}, eqs. (16) and (19).
inline double drift_denominator(double rho, double eps) {
  return std::sqrt(rho) + eps / (rho * rho);
}

// Initial state of constant alpha0 = B~^2 / rho~ (eqs. 20-21), as functions of z~.
// z~_inf = 1 + alpha0 in tilde units.
inline double initial_rho(double z, double alpha0) {
  const double c = std::cosh(z / (1.0 + alpha0));
  return 1.0 / ((1.0 + alpha0) * c * c);
}
inline double initial_B(double z, double alpha0) {
  return std::sqrt(alpha0 * initial_rho(z, alpha0));
}
inline double initial_sigma(double z, double alpha0) { return std::tanh(z / (1.0 + alpha0)); }
// eq. (21) in tilde units: v~_d = 2 alpha0 / sqrt(1+alpha0) sinh(x) / (1 + eps~ rho~^{-5/2}).
inline double initial_vd(double z, double alpha0, double eps) {
  const double x = z / (1.0 + alpha0);
  const double rho = initial_rho(z, alpha0);
  return 2.0 * alpha0 / std::sqrt(1.0 + alpha0) * std::sinh(x) /
         (1.0 + eps * std::pow(rho, -2.5));
}
// The unmagnetised (Spitzer) sheet, the end state once all flux has left: rho~ = sech^2 z~.
inline double spitzer_rho(double z) {
  const double c = std::cosh(z);
  return 1.0 / (c * c);
}

}  // namespace adl::layer
