#pragma once
// The one place for physical constants and the three unit systems:
//   SI (the edges: parameters, files in physical units),
//   code units of the paper's SPH ([l] = 200 AU, [t] = 1e3 yr, G = mu0 = 1),
//   and the nondimensional (tilde) units of Shu (1983), paper eq. (15).
// Every derived number is computed here from the SI constants; none is typed in.
#include <cmath>

namespace adl::si {
constexpr double pi = 3.14159265358979323846;
constexpr double G = 6.674e-11;          // m^3 kg^-1 s^-2
constexpr double mu0 = 4.0e-7 * pi;      // T m / A
constexpr double AU = 1.495978707e11;    // m
constexpr double yr = 3.15576e7;         // s (Julian year)
constexpr double m_H = 1.6735575e-27;    // kg
constexpr double k_B = 1.380649e-23;     // J / K
}  // namespace adl::si

namespace adl {

// Code units of the paper's section 3: [l], [t] chosen, G = 1 fixes [m], mu0 = 1 fixes [B].
struct CodeUnits {
  double length;    // m
  double time;      // s
  double mass;      // kg      = l^3 / (G t^2)
  double density;   // kg/m^3  = m / l^3
  double velocity;  // m/s     = l / t
  double B;         // T       = sqrt(mu0 [rho]) [v]
  double gamma_ad;  // m^3 kg^-1 s^-1 per code unit: [l]^3 [m]^-1 [t]^-1
  static CodeUnits from(double length_m, double time_s);
  static CodeUnits paper() { return from(200.0 * si::AU, 1e3 * si::yr); }
};

// Physical case that fixes the tilde units: central density, sound speed,
// initial magnetic-to-gas pressure ratio, drag coefficient and the ion law
// rho_i = C (rho^{1/2} + C' rho^{-2}) (eq. 2, with the eps' misprint fixed).
struct LayerCase {
  double rho0;        // kg/m^3
  double a;           // m/s
  double alpha0;      // 1
  double gamma_ad;    // m^3 kg^-1 s^-1
  double ion_c;       // kg^{1/2} m^{-3/2}
  double ion_c_prime; // kg^{5/2} m^{-15/2}
};

// Shu (1983) nondimensional units, eq. (15). x_SI = x_tilde * unit.
struct TildeUnits {
  double sigma_inf;   // kg/m^2, column density of the half layer
  double length;      // m,      a^2 / (2 pi G sigma_inf)
  double density;     // kg/m^3, 2 pi G sigma_inf^2 / a^2
  double B;           // T,      2 sigma_inf sqrt(pi mu0 G)
  double time;        // s,      inverse of the factor in eq. (15)
  double vd;          // m/s,    a sqrt(2 pi G) / (gamma_ad C)
  double velocity;    // m/s,    length / time (neutral velocity in tilde units)
  double eps_tilde;   // 1,      a^5 C' / ((2 pi G)^{5/2} sigma_inf^5)
  double z_inf;       // m,      a sqrt((1 + alpha0) / (2 pi G rho0))
  double dyn_time;    // s,      a / (2 pi G sigma_inf): the layer's dynamical time
  static TildeUnits from(const LayerCase& c);
};

}  // namespace adl
