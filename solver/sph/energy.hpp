#pragma once
// The optional energy equation of the neutral SPH (paper eq. 28; physics.md "Energy equation"),
// a self-contained module: ideal-gas equation of state in the specific internal energy u,
// pressure force and du/dt in the symmetric (energy-conserving) SPH form, an implicit
// per-particle update of the net cooling Omega(rho, T), and energy diagnostics.
//
// Eq. (28), (1/(gamma-1)) dp/dt - (gamma/(gamma-1)) (p/rho) drho/dt + rho Omega = 0, is, with
// p = (gamma-1) rho u, the first law du/dt = (p/rho^2) drho/dt - Omega.
//
// Units: any consistent set; the solver's code units (CodeUnits: [l], [t], [m] = [l]^3/(G[t]^2))
// give z in [l], v in [l]/[t], u in [l]^2/[t]^2 (J/kg / [v]^2), du/dt and Omega in [l]^2/[t]^3
// (W/kg / ([v]^2/[t])). rho is the summation density of density.hpp: in the plane-parallel
// layer a particle is a sheet (m per unit area, [m]/[l]^2), so rho is a volume density
// ([m]/[l]^3) and p a pressure ([m]/([l][t]^2)); on a plain line (the Sod test) the same
// formulas hold with m per particle and rho per length.
//
// References: Monaghan (1992), ARA&A 30, 543 (symmetric SPH, viscosity Pi_ab);
// Price (2012), J. Comput. Phys. 231, 759 (SPH energy equation, its conservation properties);
// Hernquist & Katz (1989), ApJS 70, 419 (symmetrised kernel);
// Toro (2009), "Riemann Solvers and Numerical Methods for Fluid Dynamics", ch. 4 (the test's
// exact solution).
#include <cstddef>
#include <cmath>
#include <functional>
#include <vector>

#include "solver/sph/forces.hpp"
#include "solver/core/units.hpp"

namespace adl::thermal {
struct ThermalConfig;
}

namespace adl::sph {

// ---- ideal gas ----------------------------------------------------------------------------
// p = (gamma - 1) rho u; c = sqrt(gamma p / rho) = sqrt(gamma (gamma - 1) u).
inline double ideal_gas_pressure(double rho, double u, double gamma) { return (gamma - 1.0) * rho * u; }
inline double ideal_gas_sound_speed(double u, double gamma) { return std::sqrt(gamma * (gamma - 1.0) * u); }
// Specific internal energy of pressure p at density rho: u = p / ((gamma - 1) rho).
inline double ideal_gas_energy(double rho, double p, double gamma) { return p / ((gamma - 1.0) * rho); }

// Arrays p, c of the ideal gas from rho, u (all the same length; p and c are resized to it,
// which allocates only when their size differs, i.e. once when the caller sizes them).
void ideal_gas_eos(const std::vector<double>& rho, const std::vector<double>& u, double gamma,
                   std::vector<double>& p, std::vector<double>& c);

// ---- pressure force and energy rate -------------------------------------------------------
// Symmetric SPH form (Monaghan 1992; Price 2012) with the Monaghan (1992) viscosity:
//   acc_a   = -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2 + Pi_ab) dW_ab/dz_a,
//   du_a/dt =  sum_b m_b (p_a/rho_a^2 + Pi_ab/2) v_ab dW_ab/dz_a,        v_ab = v_a - v_b,
// W_ab the Hernquist & Katz (1989) symmetrised kernel, Pi_ab = monaghan_viscosity with the pair
// mean of the per-particle sound speeds c_a. Each pair's contributions conserve momentum
// (antisymmetric acc) and total energy sum m (u + v^2/2) exactly in the time-continuous form.
// Inputs: z sorted ([l]), v ([l]/[t]), m ([m]/[l]^2, sheets), h ([l]), rho ([m]/[l]^3),
// p ([m]/([l][t]^2)), c ([l]/[t]), all of length N. Outputs acc ([l]/[t]^2) and dudt
// ([l]^2/[t]^3): the caller sizes them to N (resized here only if their size differs; no
// other allocation). Neighbours by for_each_pair (neighbours.hpp), as pressure_acceleration.
// Returns the largest signal speed met, max over pairs of c_ab + |mu_ab| for approaching pairs
// and of c_a otherwise (for the Courant step).
double pressure_energy_rates(const std::vector<double>& z, const std::vector<double>& v,
                             const std::vector<double>& mass, const std::vector<double>& h,
                             const std::vector<double>& rho, const std::vector<double>& p,
                             const std::vector<double>& c, const Viscosity& visc,
                             std::vector<double>& acc, std::vector<double>& dudt);

// ---- implicit thermal update --------------------------------------------------------------
// Net cooling per unit mass Omega(rho, u) (cooling minus heating, > 0 cools), in the units of
// u / time (code units: [l]^2/[t]^3 with rho in [m]/[l]^3 and u in [l]^2/[t]^2).
using CoolingFunction = std::function<double(double rho, double u)>;

struct ThermalStepResult {
  double u = 0;          // new specific internal energy
  int iterations = 0;    // Newton/bisection iterations (0: no cooling to solve)
  bool floored = false;  // the root lies below u_floor; u_floor returned
};

// One backward-Euler step of du/dt = du_ad - Omega(rho, u) for one particle:
//   u_new = u_old + dt du_ad - dt Omega(rho, u_new),
// with u_old > 0 (units of u), du_ad (units of u / time: the hydro rate of pressure_energy_rates,
// held over the step), dt (time), rho (the density Omega takes), u_floor > 0 (units of u).
// A negative du_ad (expansion) is taken linear in u, du_ad u_new / u_old (the p dV work
// (p/rho^2) drho/dt is proportional to u at fixed rho), so the update stays positive for any
// dt; a non-negative du_ad (compression, viscous heating) is explicit, as written above.
// Solved by Newton's method (derivative of Omega by central differences) safeguarded by
// bisection inside a bracket [lo, hi] with g(lo) < 0 < g(hi), g(u) = A u - B + dt Omega(rho, u):
// the bracket is found by halving/doubling from the cooling-free value B/A, so the step
// converges for any dt (stiff cooling never limits the time step), stays positive and, for an
// Omega increasing in u (thermally stable), has one root and no overshoot of the equilibrium
// Omega = 0. Relative tolerance rel_tol in u. Throws std::runtime_error if no bracket is found
// (heating growing faster than u without bound) or Omega is not finite.
ThermalStepResult implicit_thermal_step(double u_old, double du_ad, double dt, double rho,
                                        const CoolingFunction& omega, double u_floor = 1e-300,
                                        double rel_tol = 1e-12);

// The step for every particle: u (in: u_old, out: u_new), du_ad, rho of length N (units as
// above); omega(a, rho, u) the net cooling of particle a (it may include the particle's own
// ambipolar heating). Returns the largest iteration count. No allocation.
using ParticleCoolingFunction = std::function<double(size_t a, double rho, double u)>;
int implicit_thermal_update(std::vector<double>& u, const std::vector<double>& du_ad,
                            const std::vector<double>& rho, double dt,
                            const ParticleCoolingFunction& omega, double u_floor = 1e-300,
                            double rel_tol = 1e-12);

// Net cooling of thermal.hpp (net_cooling_per_mass, W/kg, the Goldsmith / Keto & Field /
// Goldsmith & Langer terms as switched in the config) as a CoolingFunction in code units:
// rho_code * units.density = rho in kg/m^3 (the layer's summation density is a volume density), T = u_code units.velocity^2 / c_v with
// c_v = config.specific_heat_v() (J/(kg K)), Omega_code = Omega_SI / (units.velocity^2 /
// units.time). ad_heating_w_m3 (W/m^3) is a fixed ambipolar heating added to the config's.
CoolingFunction cooling_in_code_units(const thermal::ThermalConfig& config, const CodeUnits& units,
                                      double ad_heating_w_m3 = 0.0);

// ---- diagnostics --------------------------------------------------------------------------
struct EnergyBudget {
  double kinetic = 0;  // sum m v^2 / 2
  double thermal = 0;  // sum m u
  double total() const { return kinetic + thermal; }
};
EnergyBudget energy_budget(const std::vector<double>& mass, const std::vector<double>& v,
                           const std::vector<double>& u);

}  // namespace adl::sph
