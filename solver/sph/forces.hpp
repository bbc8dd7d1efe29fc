#pragma once
// Accelerations of the neutral particles (paper section 3), code units (G = 1).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace adl::sph {

// Artificial viscosity of Monaghan (1992): Pi_ab = (-alpha c mu_ab + beta mu_ab^2) / rho_ab for
// approaching pairs, mu_ab = h_ab v_ab z_ab / (z_ab^2 + 0.01 h_ab^2), bars are pair means.
struct Viscosity {
  double alpha = 1.0;
  double beta = 2.0;
};
double monaghan_viscosity(double dz, double dv, double h_mean, double rho_mean, double c,
                          const Viscosity& visc);

// Isothermal pressure p = a^2 rho in the symmetric SPH form with the viscosity:
//   acc_a = -sum_b m_b (p_a / rho_a^2 + p_b / rho_b^2 + Pi_ab) dW_ab/dz_a,
// W_ab symmetrised (Hernquist & Katz 1989). Pairwise antisymmetric, so momentum is conserved.
// z sorted. Returns the largest signal speed c + |mu| met (for diagnostics).
double pressure_acceleration(const std::vector<double>& z, const std::vector<double>& v,
                             const std::vector<double>& mass, const std::vector<double>& h,
                             const std::vector<double>& rho, double sound_speed,
                             const Viscosity& visc, std::vector<double>& acc);

// The pressure force of the particles k with given[k] != 0 (the closed edge's boundary
// neutrals) on the others when their p_k / rho_k^2 is p_over_rho2[k] instead of a^2 / rho_k:
// adds -m_k (p_over_rho2[k] - a^2 / rho_k) dW_ak/dz_a to acc_a of every particle a not given
// (pairs within the symmetrised kernel's support, as pressure_acceleration). z sorted.
void correct_pressure_of(const std::vector<std::uint8_t>& given, const std::vector<double>& z,
                         const std::vector<double>& mass, const std::vector<double>& h,
                         const std::vector<double>& rho, double sound_speed,
                         const std::vector<double>& p_over_rho2, std::vector<double>& acc);

// Self-gravity of the plane-parallel layer, eq. (25): acc = -+ 4 pi G sigma, sigma the mass
// per area between the mid-plane z = 0 and the particle (cumulative sum over the sorted
// particles, half of the particle's own mass). Minus for z > 0, plus for z < 0.
void layer_gravity(const std::vector<double>& z, const std::vector<double>& mass, double G,
                   std::vector<double>& acc, std::vector<double>& sigma);

}  // namespace adl::sph
