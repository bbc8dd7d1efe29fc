#include "solver/sph/energy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/physics/thermal.hpp"
#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"

namespace adl::sph {

void ideal_gas_eos(const std::vector<double>& rho, const std::vector<double>& u, double gamma,
                   std::vector<double>& p, std::vector<double>& c) {
  const size_t n = rho.size();
  if (p.size() != n) p.resize(n);
  if (c.size() != n) c.resize(n);
  for (size_t k = 0; k < n; ++k) {
    p[k] = ideal_gas_pressure(rho[k], u[k], gamma);
    c[k] = ideal_gas_sound_speed(u[k], gamma);
  }
}

double pressure_energy_rates(const std::vector<double>& z, const std::vector<double>& v,
                             const std::vector<double>& m, const std::vector<double>& h,
                             const std::vector<double>& rho, const std::vector<double>& p,
                             const std::vector<double>& c, const Viscosity& visc,
                             std::vector<double>& acc, std::vector<double>& dudt) {
  const size_t n = z.size();
  if (acc.size() != n) acc.resize(n);
  if (dudt.size() != n) dudt.resize(n);
  std::fill(acc.begin(), acc.end(), 0.0);
  std::fill(dudt.begin(), dudt.end(), 0.0);
  double vsig = 0.0;
  for (size_t k = 0; k < n; ++k) vsig = std::max(vsig, c[k]);
  // Monaghan (1992) / Price (2012): the same pair term (P_a + P_b + Pi_ab) dW_ab drives the
  // momentum of both particles and, times v_ab, their thermal energy, so the work done on one
  // side is the heat gained on the other: sum m (u + v^2/2) is conserved pair by pair.
  for_each_pair(z, h, [&](size_t i, size_t j, double dz) {
    const double grad = kernel_gradient_sym(dz, h[i], h[j]);  // dW_ij/dz_i (Hernquist & Katz)
    const double dv = v[i] - v[j];
    const double h_mean = 0.5 * (h[i] + h[j]);
    const double c_mean = 0.5 * (c[i] + c[j]);
    const double pi_ij = monaghan_viscosity(dz, dv, h_mean, 0.5 * (rho[i] + rho[j]), c_mean, visc);
    if (pi_ij > 0.0) {
      const double mu = std::abs(h_mean * dv * dz / (dz * dz + 0.01 * h_mean * h_mean));
      vsig = std::max(vsig, c_mean + mu);
    }
    const double pi_over_rho2 = p[i] / (rho[i] * rho[i]);
    const double pj_over_rho2 = p[j] / (rho[j] * rho[j]);
    const double term = pi_over_rho2 + pj_over_rho2 + pi_ij;
    acc[i] -= m[j] * term * grad;
    acc[j] += m[i] * term * grad;
    // v_ji dW_ji/dz_j = (-dv)(-grad) = dv grad: both particles take the same sign
    const double w = dv * grad;
    dudt[i] += m[j] * (pi_over_rho2 + 0.5 * pi_ij) * w;
    dudt[j] += m[i] * (pj_over_rho2 + 0.5 * pi_ij) * w;
  });
  return vsig;
}

namespace {

// The solver of implicit_thermal_step for any callable omega(u) (rho fixed), so that the
// per-particle loop needs no std::function built per particle.
template <class Omega>
ThermalStepResult thermal_step(double u_old, double du_ad, double dt, const Omega& omega,
                               double u_floor, double rel_tol) {
  if (!(u_old > 0.0) || !(dt >= 0.0) || !(u_floor > 0.0))
    throw std::invalid_argument("implicit_thermal_step: needs u_old > 0, dt >= 0, u_floor > 0 (u_old = " +
                                std::to_string(u_old) + ", dt = " + std::to_string(dt) + ")");
  ThermalStepResult r;
  // g(u) = A u - B + dt Omega(rho, u): backward Euler, the expansion part of du_ad linear in u.
  const double A = du_ad < 0.0 ? 1.0 - dt * du_ad / u_old : 1.0;
  const double B = u_old + (du_ad > 0.0 ? dt * du_ad : 0.0);
  auto om = [&](double u) {
    const double w = omega(u);
    if (!std::isfinite(w))
      throw std::runtime_error("implicit_thermal_step: Omega(rho, u) not finite at u = " + std::to_string(u));
    return w;
  };
  auto g = [&](double u) { return A * u - B + dt * om(u); };
  const double x0 = B / A;  // the value without cooling
  if (dt == 0.0) {
    r.u = std::max(x0, u_floor);
    return r;
  }
  const double g0 = g(x0);
  if (g0 == 0.0) {
    r.u = x0;
    return r;
  }
  // Bracket: net cooling at x0 -> the root lies below (halve), net heating -> above (double).
  double lo = x0, hi = x0, g_lo = g0, g_hi = g0;
  if (g0 > 0.0) {
    while (true) {
      hi = lo, g_hi = g_lo;
      lo = 0.5 * lo;
      if (lo < u_floor) {
        lo = u_floor;
        g_lo = g(lo);
        if (g_lo >= 0.0) {  // cooling so strong the root lies below the floor
          r.u = u_floor;
          r.floored = true;
          return r;
        }
        break;
      }
      g_lo = g(lo);
      ++r.iterations;
      if (g_lo < 0.0) break;
    }
  } else {
    for (int k = 0;; ++k) {
      lo = hi, g_lo = g_hi;
      hi = 2.0 * hi;
      g_hi = g(hi);
      ++r.iterations;
      if (g_hi > 0.0) break;
      if (k > 2000 || !std::isfinite(hi))
        throw std::runtime_error("implicit_thermal_step: heating without bound, no bracket above u = " +
                                 std::to_string(x0));
    }
  }
  // Safeguarded Newton inside [lo, hi]: a Newton step that leaves the bracket, or does not at
  // least halve |g|, is replaced by bisection (geometric when the bracket spans a decade).
  double x = std::abs(g_lo) < std::abs(g_hi) ? lo : hi;
  double gx = x == lo ? g_lo : g_hi;
  for (int it = 0; it < 200; ++it) {
    ++r.iterations;
    const double du = 1e-6 * x;
    const double dg = A + dt * (om(x + du) - om(x - du)) / (2.0 * du);
    double x_new = (dg > 0.0 && std::isfinite(dg)) ? x - gx / dg : lo - 1.0;  // lo - 1: reject
    // converged: the Newton correction is below the tolerance (x may sit on a bracket end, and
    // g at round-off level need not halve any more)
    if (std::abs(x_new - x) <= rel_tol * x) {
      x = std::clamp(x_new, lo, hi);
      break;
    }
    bool newton = x_new > lo && x_new < hi;
    double g_new = 0.0;
    if (newton) {
      g_new = g(x_new);
      newton = std::abs(g_new) <= 0.5 * std::abs(gx);
    }
    if (!newton) {
      x_new = hi > 10.0 * lo ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
      g_new = g(x_new);
    }
    const double step = std::abs(x_new - x);
    x = x_new, gx = g_new;
    if (gx == 0.0) break;
    (gx < 0.0 ? lo : hi) = x;
    if (step <= rel_tol * x || hi - lo <= rel_tol * x) break;
  }
  r.u = std::max(x, u_floor);
  r.floored = x < u_floor;
  return r;
}

}  // namespace

ThermalStepResult implicit_thermal_step(double u_old, double du_ad, double dt, double rho,
                                        const CoolingFunction& omega, double u_floor,
                                        double rel_tol) {
  return thermal_step(u_old, du_ad, dt, [&](double u) { return omega(rho, u); }, u_floor, rel_tol);
}

int implicit_thermal_update(std::vector<double>& u, const std::vector<double>& du_ad,
                            const std::vector<double>& rho, double dt,
                            const ParticleCoolingFunction& omega, double u_floor, double rel_tol) {
  int max_it = 0;
  for (size_t a = 0; a < u.size(); ++a) {
    const double r = rho[a];
    const ThermalStepResult s =
        thermal_step(u[a], du_ad[a], dt, [&](double x) { return omega(a, r, x); }, u_floor, rel_tol);
    u[a] = s.u;
    max_it = std::max(max_it, s.iterations);
  }
  return max_it;
}

CoolingFunction cooling_in_code_units(const thermal::ThermalConfig& config, const CodeUnits& units,
                                      double ad_heating_w_m3) {
  const double cv = config.specific_heat_v();                // J/(kg K)
  const double u_unit = units.velocity * units.velocity;     // J/kg per code unit of u
  const double omega_unit = u_unit / units.time;             // W/kg per code unit of Omega
  return [config, cv, u_unit, omega_unit, rho_unit = units.density, ad_heating_w_m3](double rho,
                                                                                      double u) {
    const double T = u * u_unit / cv;
    return thermal::net_cooling_per_mass(rho * rho_unit, T, ad_heating_w_m3, config) / omega_unit;
  };
}

EnergyBudget energy_budget(const std::vector<double>& m, const std::vector<double>& v,
                           const std::vector<double>& u) {
  EnergyBudget e;
  for (size_t k = 0; k < m.size(); ++k) {
    e.kinetic += 0.5 * m[k] * v[k] * v[k];
    e.thermal += m[k] * u[k];
  }
  return e;
}

}  // namespace adl::sph
