#pragma once
// Small pure functions of the isothermal magnetised layer in tilde units
// (Shu 1983; paper eqs. 15-21, eps' misprint corrected as in physics.md).
#include <cmath>

#include "solver/core/units.hpp"

namespace adl::layer {

// The layer's scale height z_inf = a sqrt((1 + alpha0) / (2 pi G rho0)) (eq. 20), in any
// consistent units: SI with G = si::G, code units with G = 1.
inline double z_inf(double a, double rho0, double alpha0, double G) {
  return a * std::sqrt((1.0 + alpha0) / (2.0 * si::pi * G * rho0));
}
// z_inf in tilde units (eq. 15): 1 + alpha0.
inline double z_inf_tilde(double alpha0) { return 1.0 + alpha0; }

// Eq. (2), the ion density law with the eps' misprint corrected (physics.md):
// rho_i = C (rho^{1/2} + C' rho^{-2}), in any consistent units (SI or code).
inline double ion_density(double rho, double C, double C_prime) {
  return C * (std::sqrt(rho) + C_prime / (rho * rho));
}

// Drift denominator rho~^{1/2} + eps~ rho~^{-2}, eqs. (16) and (19).
inline double drift_denominator(double rho, double eps) {
  return std::sqrt(rho) + eps / (rho * rho);
}

// Initial state of constant alpha0 = B~^2 / rho~ (eqs. 20-21), as functions of z~.
inline double initial_rho(double z, double alpha0) {
  const double c = std::cosh(z / z_inf_tilde(alpha0));
  return 1.0 / (z_inf_tilde(alpha0) * c * c);
}
inline double initial_B(double z, double alpha0) {
  return std::sqrt(alpha0 * initial_rho(z, alpha0));
}
inline double initial_sigma(double z, double alpha0) { return std::tanh(z / z_inf_tilde(alpha0)); }
// eq. (21) in tilde units: v~_d = 2 alpha0 / sqrt(1+alpha0) sinh(x) / (1 + eps~ rho~^{-5/2}).
inline double initial_vd(double z, double alpha0, double eps) {
  const double x = z / z_inf_tilde(alpha0);
  const double rho = initial_rho(z, alpha0);
  return 2.0 * alpha0 / std::sqrt(z_inf_tilde(alpha0)) * std::sinh(x) /
         (1.0 + eps * std::pow(rho, -2.5));
}
// The unmagnetised (Spitzer) sheet, the end state once all flux has left: rho~ = sech^2 z~.
inline double spitzer_rho(double z) {
  const double c = std::cosh(z);
  return 1.0 / (c * c);
}

}  // namespace adl::layer
