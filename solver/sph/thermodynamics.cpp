#include "solver/sph/sph_solver.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "solver/sph/boundaries.hpp"
#include "solver/sph/energy.hpp"
#include "solver/sph/ions.hpp"
#include "solver/physics/thermal.hpp"

namespace adl::sph {

// ---- energy equation (eq. 28) -----------------------------------------------------------
// u over dt: the adiabatic rate du/dt of the step's start (pressure_energy_rates, held), the
// net cooling Omega(rho, u_new) implicit per particle (energy.hpp, backward Euler, any dt), at
// the start's rho, rho_i and v_d. Ambipolar heating gamma_AD rho_i rho v_d^2 (W/m^3) from the
// neutral's own rho_i and v_d (zero with the drift off: the ions then do not slip). The
// radiated energy sum m Omega(u_new) dt is booked over every neutral.
void SphSolver::advance_internal_energy(double dt) {
  const CodeUnits& cu = cfg_.code;
  const thermal::ThermalConfig& tc = cfg_.thermal;
  const double cv = tc.specific_heat_v();
  const double u_unit = cu.velocity * cu.velocity, omega_unit = u_unit / cu.time;
  const double rho_unit = cu.density;
  ad_w_m3_.assign(n_.size(), 0.0);
  if (tc.ad && cfg_.drift) {
    const double gad = cfg_.gamma_ad * cu.gamma_ad;  // m^3 kg^-1 s^-1
    for (size_t k = 0; k < n_.size(); ++k)
      ad_w_m3_[k] = thermal::ad_heating_si(gad, n_.rho_i[k] * rho_unit, n_.rho[k] * rho_unit,
                                           n_.vd[k] * cu.velocity);
  }
  const bool any = tc.line || tc.gas_grain || tc.cr || (tc.ad && cfg_.drift);
  const auto omega = [&](size_t k, double rho, double u) {
    if (!any) return 0.0;
    return thermal::net_cooling_per_mass(rho * rho_unit, u * u_unit / cv, ad_w_m3_[k], tc) /
           omega_unit;
  };
  implicit_thermal_update(n_.u, n_.dudt, n_.rho, dt, omega, 1e-12 * n_.u[0] + 1e-300);
  if (any) {
    double r = 0.0;
    for (size_t k = 0; k < n_.size(); ++k) r += n_.mass[k] * omega(k, n_.rho[k], n_.u[k]);
    radiated_ += r * dt;
  }
}

// Boundary neutrals: u of the outermost cloud neutral on their side (constant extrapolation,
// as their accelerations by default), set after every sort; the change it makes to sum m u is
// booked as boundary work.
void SphSolver::set_boundary_energy() {
  scratch_.assign(n_.u.begin(), n_.u.end());
  extrapolate_from_cloud(n_.z, n_.flag, n_.u, 0);
  for (size_t k = 0; k < n_.size(); ++k)
    if (!is_cloud(n_.flag[k])) boundary_work_ += n_.mass[k] * (n_.u[k] - scratch_[k]);
}

// Thermal fields at points of neutral density rho, temperature T, ion density rho_i and drift
// v_d (code units but T in K), as fd_thermal outputs them: the rates by term (W/m^3), Field's
// isobaric criterion with the magnetic force held fixed along the isobar (Gamma_AD / rho ~
// rho^{-5/2}, as fd_thermal), the flag and the growth time (yr).
void SphSolver::thermal_fields(const std::vector<double>& rho, const std::vector<double>& T,
                               const std::vector<double>& rho_i, const std::vector<double>& vd,
                               std::vector<std::pair<std::string, std::vector<double>>>& out) const {
  const CodeUnits& cu = cfg_.code;
  const thermal::ThermalConfig& tc = cfg_.thermal;
  const size_t n = rho.size();
  std::vector<double> line(n), gd(n), cr(n), ad(n), crit(n), unstable(n), growth(n);
  const double gad = cfg_.gamma_ad * cu.gamma_ad;
  for (size_t k = 0; k < n; ++k) {
    const double r = rho[k] * cu.density;
    const double a = (tc.ad && cfg_.drift)
                         ? thermal::ad_heating_si(gad, rho_i[k] * cu.density, r, vd[k] * cu.velocity)
                         : 0.0;
    const thermal::Rates rt = thermal::rates(r, T[k], a, tc);
    line[k] = rt.line, gd[k] = rt.gas_grain, cr[k] = rt.cr, ad[k] = rt.ad;
    const double base = ion_density(r / cu.density, cfg_.ion_c, cfg_.ion_c_prime) * r;
    auto om = [&](double rr, double tt) {
      const double ri = ion_density(rr / cu.density, cfg_.ion_c, cfg_.ion_c_prime) * rr;
      return thermal::net_cooling_per_mass(rr, tt, a * base / ri, tc);
    };
    crit[k] = thermal::isobaric_criterion(om, r, T[k]);
    unstable[k] = crit[k] < 0.0 ? 1.0 : 0.0;
    const double g = thermal::isobaric_growth_time(om, r, T[k], tc.specific_heat_p());
    growth[k] = std::isfinite(g) ? g / si::yr : 0.0;
  }
  out = {{"T_K", T},           {"Lambda_line_W_m3", line}, {"Lambda_gd_W_m3", gd},
         {"Gamma_CR_W_m3", cr}, {"Gamma_AD_W_m3", ad},      {"criterion", crit},
         {"unstable", unstable}, {"growth_time_yr", growth}};
}

}  // namespace adl::sph
