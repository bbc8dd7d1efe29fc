#pragma once
// Heating and cooling of the molecular gas (physics.md; paper eq. 28), each term a
// separate function with its reference. Rates per unit volume in cgs as published
// (erg cm^-3 s^-1), converted once to SI (W m^-3) in rates(); Omega is per unit mass (W/kg).
//   line cooling    Lambda = alpha(n) (T/10 K)^beta(n)       Goldsmith (2001), undepleted;
//                   below n = 1e2 (outside the table) alpha ~ n^2, the low-density limit
//   gas-grain       Lambda_gd = c n^2 T^{1/2} (T - T_d)      Keto & Field (2005)
//   cosmic rays     Gamma_CR = 3.2e-28 (zeta/1e-17) n        Goldsmith & Langer (1978)
//   ambipolar       Gamma_AD = gamma_AD rho_i rho v_d^2      paper eq. (1) times v_d
// n = n(H2), approximated as rho / (mu_neutral m_H).
#include <array>
#include <functional>
#include <vector>

namespace adl {
class Params;
}

namespace adl::thermal {

struct CoolingEntry {
  double log_n;  // log10 n(H2) / cm^-3
  double alpha;  // erg cm^-3 s^-1
  double beta;
};
// The table of physics.md (Goldsmith 2001), n(H2) = 1e2 ... 1e7 cm^-3.
const std::vector<CoolingEntry>& goldsmith2001_table();

struct ThermalConfig {
  bool line = true, gas_grain = true, cr = true, ad = true;
  double gamma = 5.0 / 3.0;
  double zeta = 3e-17;           // 1/s
  double cr_coeff = 3.2e-28;     // erg/s per H2 at zeta = 1e-17
  double T_dust = 10.0;          // K
  double gas_grain_coeff = 1e-33;
  double mu = 2.3;               // mean molecular mass, m_H
  std::vector<CoolingEntry> table = goldsmith2001_table();
  static ThermalConfig from(const Params& p);
  double n_of_rho(double rho_si) const;        // cm^-3
  double specific_heat_p() const;              // c_p, J/(kg K)
  double specific_heat_v() const;              // c_v, J/(kg K)
};

// cgs rates, erg cm^-3 s^-1.
double line_cooling_cgs(double n, double T, const ThermalConfig& c);
double gas_grain_cooling_cgs(double n, double T, const ThermalConfig& c);
double cr_heating_cgs(double n, const ThermalConfig& c);
// SI, W m^-3.
double ad_heating_si(double gamma_ad, double rho_i, double rho, double v_d);

struct Rates {  // W m^-3, each term as switched on in the config (0 when off)
  double line = 0, gas_grain = 0, cr = 0, ad = 0;
  double net_cooling() const { return line + gas_grain - cr - ad; }
};
Rates rates(double rho_si, double T, double ad_heating_w_m3, const ThermalConfig& c);
// Omega = (Lambda + Lambda_gd - Gamma_CR - Gamma_AD) / rho, W/kg.
double net_cooling_per_mass(double rho_si, double T, double ad_heating_w_m3, const ThermalConfig& c);

// T where heating balances cooling at fixed n (no AD heating unless given), by bisection
// in log T on [T_lo, T_hi]; throws if the net rate does not change sign there.
double equilibrium_temperature(double n_cm3, const ThermalConfig& c, double T_lo = 1.0,
                               double T_hi = 1e4, double ad_heating_w_m3 = 0.0);

// Field (1965) isobaric criterion: d(Omega/T)/dT at constant pressure (rho T fixed);
// negative means thermally unstable. omega(rho, T) in any consistent units.
double isobaric_criterion(const std::function<double(double, double)>& omega, double rho, double T);
// e-folding time of the isobaric condensation mode, c_p / (T |d(Omega/T)/dT|_p) (s); inf if stable.
double isobaric_growth_time(const std::function<double(double, double)>& omega, double rho, double T,
                            double c_p);

// Implicit (backward Euler) isobaric update c_p dT/dt = -Omega(rho, T): stable for any dt;
// solved by bisection-safeguarded Newton in T.
double isobaric_step(double T, double dt, double rho_si, double ad_heating_w_m3,
                     const ThermalConfig& c);

}  // namespace adl::thermal
