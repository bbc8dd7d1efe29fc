#pragma once
// The magnetic pressure force on the 2D layer's ions and its drift, stated once for the force
// (sph2d_forces.cpp) and the implicit drift's Jacobian (implicit_drift2d.cpp).

namespace adl::sph2d {

// The pair weight (P - P_s) / (Omega B^2) of the symmetric grad-h form, P = B^2 (layer
// units), less the envelope's P_s on the surface.
inline double magnetic_pair_weight(double B, double omega, double p_surface) {
  return (B * B - p_surface) / (omega * B * B);
}

// k of v_d = k F (eq. 24 in vector form): tau B / (2 Phi rho_n rho_i'), F the force on the
// ion's volume Phi / B; 0 where the ion has no neutrals (it does not drift).
inline double drift_coefficient(double tau, double B, double flux, double rho_n, double rho_i) {
  const double denom = 2.0 * rho_n * rho_i;
  return denom > 0.0 ? tau * B / (flux * denom) : 0.0;
}

}  // namespace adl::sph2d
