#include "solver/physics/thermal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/core/params.hpp"
#include "solver/core/units.hpp"

namespace adl::thermal {
namespace {
constexpr double kCgsToSi = 0.1;  // erg cm^-3 s^-1 -> W m^-3 (1e-7 J / 1e-6 m^3)

// alpha(n), beta(n): log10 alpha and beta linear in log10 n inside the table; below it the
// low-density limit (every collisional excitation radiated: Lambda ~ n^2), above it constant.
void interpolate(const std::vector<CoolingEntry>& t, double n, double* alpha, double* beta) {
  const double x = std::log10(std::max(n, 1e-300));
  if (x <= t.front().log_n) {
    *alpha = t.front().alpha * std::pow(10.0, 2.0 * (x - t.front().log_n)), *beta = t.front().beta;
    return;
  }
  if (x >= t.back().log_n) {
    *alpha = t.back().alpha, *beta = t.back().beta;
    return;
  }
  size_t j = 1;
  while (t[j].log_n < x) ++j;
  const double f = (x - t[j - 1].log_n) / (t[j].log_n - t[j - 1].log_n);
  *alpha = std::pow(10.0, (1 - f) * std::log10(t[j - 1].alpha) + f * std::log10(t[j].alpha));
  *beta = (1 - f) * t[j - 1].beta + f * t[j].beta;
}
}  // namespace

const std::vector<CoolingEntry>& goldsmith2001_table() {
  static const std::vector<CoolingEntry> t = {
      {2.0, 6.3e-26, 1.4}, {2.5, 3.2e-25, 1.8}, {3.0, 1.1e-24, 2.4}, {4.0, 5.6e-24, 2.7},
      {5.0, 2.3e-23, 3.0}, {6.0, 4.9e-23, 3.4}, {7.0, 7.4e-23, 3.8}};
  return t;
}

ThermalConfig ThermalConfig::from(const Params& p) {
  ThermalConfig c;
  c.line = p.boolean("line_cooling");
  c.gas_grain = p.boolean("gas_grain_cooling");
  c.cr = p.boolean("cr_heating");
  c.ad = p.boolean("ad_heating");
  c.gamma = p.real("gamma_adiabatic");
  c.zeta = p.real("cr_ionisation_rate");
  c.cr_coeff = p.real("cr_heating_coeff");
  c.T_dust = p.real("dust_temperature");
  c.gas_grain_coeff = p.real("gas_grain_coeff");
  c.mu = p.real("mu_neutral");
  for (size_t i = 0; i < c.table.size(); ++i) {
    c.table[i].alpha = p.real("line_alpha_" + std::to_string(i));
    c.table[i].beta = p.real("line_beta_" + std::to_string(i));
  }
  return c;
}

double ThermalConfig::n_of_rho(double rho) const { return rho / (mu * si::m_H) * 1e-6; }
double ThermalConfig::specific_heat_v() const { return si::k_B / (mu * si::m_H) / (gamma - 1.0); }
double ThermalConfig::specific_heat_p() const { return gamma * specific_heat_v(); }

double line_cooling_cgs(double n, double T, const ThermalConfig& c) {
  double alpha, beta;
  interpolate(c.table, n, &alpha, &beta);
  return alpha * std::pow(T / 10.0, beta);
}

double gas_grain_cooling_cgs(double n, double T, const ThermalConfig& c) {
  return c.gas_grain_coeff * n * n * std::sqrt(T) * (T - c.T_dust);
}

double cr_heating_cgs(double n, const ThermalConfig& c) { return c.cr_coeff * (c.zeta / 1e-17) * n; }

double ad_heating_si(double gamma_ad, double rho_i, double rho, double v_d) {
  return gamma_ad * rho_i * rho * v_d * v_d;
}

Rates rates(double rho, double T, double ad, const ThermalConfig& c) {
  const double n = c.n_of_rho(rho);
  Rates r;
  if (c.line) r.line = kCgsToSi * line_cooling_cgs(n, T, c);
  if (c.gas_grain) r.gas_grain = kCgsToSi * gas_grain_cooling_cgs(n, T, c);
  if (c.cr) r.cr = kCgsToSi * cr_heating_cgs(n, c);
  if (c.ad) r.ad = ad;
  return r;
}

double net_cooling_per_mass(double rho, double T, double ad, const ThermalConfig& c) {
  return rates(rho, T, ad, c).net_cooling() / rho;
}

double equilibrium_temperature(double n, const ThermalConfig& c, double T_lo, double T_hi,
                               double ad) {
  const double rho = n * 1e6 * c.mu * si::m_H;
  auto f = [&](double T) { return net_cooling_per_mass(rho, T, ad, c); };
  double lo = std::log(T_lo), hi = std::log(T_hi);
  const double f_lo = f(T_lo), f_hi = f(T_hi);
  if (!(f_lo < 0.0 && f_hi > 0.0))
    throw std::runtime_error("equilibrium_temperature: heating and cooling do not balance between " +
                             std::to_string(T_lo) + " K and " + std::to_string(T_hi) + " K at n = " +
                             std::to_string(n) + " cm^-3");
  for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(std::exp(mid)) < 0.0 ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

double isobaric_criterion(const std::function<double(double, double)>& omega, double rho, double T) {
  const double h = 1e-4 * T;
  auto f = [&](double Tp) { return omega(rho * T / Tp, Tp) / Tp; };  // rho T = const
  return (f(T + h) - f(T - h)) / (2.0 * h);
}

double isobaric_growth_time(const std::function<double(double, double)>& omega, double rho, double T,
                            double c_p) {
  const double d = isobaric_criterion(omega, rho, T);
  if (d >= 0.0) return std::numeric_limits<double>::infinity();
  return c_p / (T * -d);
}

double isobaric_step(double T, double dt, double rho, double ad, const ThermalConfig& c) {
  const double cp = c.specific_heat_p();
  // g(T') = T' - T + dt Omega(rho, T') / c_p, increasing in T' where cooling rises with T.
  auto g = [&](double Tp) { return Tp - T + dt * net_cooling_per_mass(rho, Tp, ad, c) / cp; };
  double lo = 1e-3, hi = std::max(2.0 * T, 10.0);
  while (g(hi) < 0.0 && hi < 1e8) hi *= 4.0;
  if (g(lo) > 0.0) return lo;  // cooling so strong the gas would go below 1 mK: clamp
  double x = std::clamp(T, lo, hi);
  for (int it = 0; it < 100; ++it) {
    const double gx = g(x);
    if (gx < 0.0) lo = x; else hi = x;
    if (hi - lo <= 1e-12 * hi) break;
    const double h = 1e-6 * x;
    const double slope = (g(x + h) - gx) / h;
    double next = slope > 0.0 ? x - gx / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: bisect
    if (std::abs(next - x) <= 1e-13 * x) {
      x = next;
      break;
    }
    x = next;
  }
  return x;
}

}  // namespace adl::thermal
