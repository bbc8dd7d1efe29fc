#include "solver/sph/thermodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "solver/physics/thermal.hpp"
#include "solver/sph/boundaries.hpp"
#include "solver/sph/energy.hpp"
#include "solver/sph/forces.hpp"
#include "solver/sph/ions.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/sph/sph_solver.hpp"

namespace adl::sph {
namespace {

// p = a^2 rho: the pressure of forces.hpp, one sound speed a everywhere.
class Isothermal final : public Thermodynamics {
 public:
  void pressure(Neutrals& n, const SphConfig& c) override {
    pressure_acceleration(n.z, n.v, n.mass, n.h, n.rho, c.sound_speed, c.viscosity,
                          n.acc_pressure);
    c_.assign(n.size(), c.sound_speed);
  }
  void sound_speed_at_ions(const std::vector<double>& z_ions, const Neutrals&,
                           const SphConfig& c) override {
    c_ions_.assign(z_ions.size(), c.sound_speed);
  }
  double specific_energy(const Neutrals&, size_t, const SphConfig& c) const override {
    return c.sound_speed * c.sound_speed / (c.thermal.gamma - 1.0);
  }
};

// Eq. (28): u per neutral, p = (gamma - 1) rho u.
class EnergyEquation final : public Thermodynamics {
 public:
  void initialise(Neutrals& n, const SphConfig& c) const override;
  void scale_energy(Neutrals& n, double factor) const override {
    if (factor != 1.0)
      for (double& u : n.u) u *= factor;
  }
  void set_boundary(Neutrals& n) override;
  void pressure(Neutrals& n, const SphConfig& c) override;
  void sound_speed_at_ions(const std::vector<double>& z_ions, const Neutrals& n,
                           const SphConfig& c) override {
    interpolate_from_nearest(z_ions, n.z, c_, c.neville_points, c_ions_);
  }
  void begin_step(const Neutrals& n) override;
  void advance(Neutrals& n, const SphConfig& c, double dt) override;
  void end_step(const Neutrals& n, double dt, bool kdk) override;
  double specific_energy(const Neutrals& n, size_t k, const SphConfig&) const override {
    return n.u[k];
  }
  void add_profile_fields(const SphSolver& s, Profile& p) const override;
  void add_table_fields(const SphSolver& s, ParticleTable& t) const override;
  void add_diagnostics(const SphSolver& s, Diagnostics& d) const override;
  void save(const Neutrals& n, SolverState& st) const override;
  void restore(const SolverState& st, Neutrals& n) override;

 private:
  using Fields = std::vector<std::pair<std::string, std::vector<double>>>;
  // per-particle thermal fields at density rho (code), T (K), rho_i (code), v_d (code)
  static void thermal_fields(const SphConfig& c, const std::vector<double>& rho,
                             const std::vector<double>& T, const std::vector<double>& rho_i,
                             const std::vector<double>& vd, Fields& out);
  static std::vector<double> temperatures(const SphSolver& s);  // K, per neutral

  std::vector<double> p_, acc_free_;  // pressure; the forces' own accelerations
  std::vector<double> bw_v_, bw_d_;   // boundary work, by neutral id
  std::vector<double> ad_w_m3_;       // AD heating per neutral, W/m^3
  std::vector<double> u_before_;      // u before the boundary's
};

// u of the isothermal layer's pressure p = a^2 rho, so the start is the same equilibrium
// (p = (gamma - 1) rho u)
void EnergyEquation::initialise(Neutrals& n, const SphConfig& c) const {
  const double a = c.sound_speed;
  const double u0 = a * a / (c.thermal.gamma - 1.0);
  std::fill(n.u.begin(), n.u.end(), u0);
  std::fill(n.dudt.begin(), n.dudt.end(), 0.0);
}

// Boundary neutrals: u of the outermost cloud neutral on their side (constant extrapolation,
// as their accelerations by default), set after every sort; the change it makes to sum m u is
// booked as boundary work.
void EnergyEquation::set_boundary(Neutrals& n) {
  u_before_.assign(n.u.begin(), n.u.end());
  extrapolate_from_cloud(n.z, n.flag, n.u, 0);
  for (size_t k = 0; k < n.size(); ++k)
    if (!is_cloud(n.flag[k])) boundary_work_ += n.mass[k] * (n.u[k] - u_before_[k]);
}

// p = (gamma - 1) rho u, symmetric form with du/dt (energy.hpp); the forces' own
// accelerations kept for the boundary work
void EnergyEquation::pressure(Neutrals& n, const SphConfig& c) {
  ideal_gas_eos(n.rho, n.u, c.thermal.gamma, p_, c_);
  pressure_energy_rates(n.z, n.v, n.mass, n.h, n.rho, p_, c_, c.viscosity, n.acc_pressure,
                        n.dudt);
  acc_free_.resize(n.size());
  for (size_t k = 0; k < n.size(); ++k) acc_free_[k] = n.acc_pressure[k];
}

// boundary work: the start velocity and assigned-minus-force acceleration
void EnergyEquation::begin_step(const Neutrals& n) {
  long max_id = 0;
  for (long id : n.id) max_id = std::max(max_id, id);
  bw_v_.assign(size_t(max_id + 1), 0.0);
  bw_d_.assign(size_t(max_id + 1), 0.0);
  for (size_t k = 0; k < n.size(); ++k) {
    if (is_cloud(n.flag[k])) continue;
    bw_v_[size_t(n.id[k])] = n.v[k];
    bw_d_[size_t(n.id[k])] = n.acc[k] - n.acc_gravity[k] - acc_free_[k];
  }
}

// u over dt: the adiabatic rate du/dt of the step's start (pressure_energy_rates, held), the
// net cooling Omega(rho, u_new) implicit per particle (energy.hpp, backward Euler, any dt), at
// the start's rho, rho_i and v_d. Ambipolar heating gamma_AD rho_i rho v_d^2 (W/m^3) from the
// neutral's own rho_i and v_d (zero with the drift off: the ions then do not slip). The
// radiated energy sum m Omega(u_new) dt is booked over every neutral.
void EnergyEquation::advance(Neutrals& n, const SphConfig& c, double dt) {
  const CodeUnits& cu = c.code;
  const thermal::ThermalConfig& tc = c.thermal;
  const double cv = tc.specific_heat_v();
  const double u_unit = cu.velocity * cu.velocity, omega_unit = u_unit / cu.time;
  const double rho_unit = cu.density;
  ad_w_m3_.assign(n.size(), 0.0);
  if (tc.ad && c.drift) {
    const double gad = c.gamma_ad * cu.gamma_ad;  // m^3 kg^-1 s^-1
    for (size_t k = 0; k < n.size(); ++k)
      ad_w_m3_[k] = thermal::ad_heating_si(gad, n.rho_i[k] * rho_unit, n.rho[k] * rho_unit,
                                           n.vd[k] * cu.velocity);
  }
  const bool any = tc.line || tc.gas_grain || tc.cr || (tc.ad && c.drift);
  const auto omega = [&](size_t k, double rho, double u) {
    if (!any) return 0.0;
    return thermal::net_cooling_per_mass(rho * rho_unit, u * u_unit / cv, ad_w_m3_[k], tc) /
           omega_unit;
  };
  implicit_thermal_update(n.u, n.dudt, n.rho, dt, omega, 1e-12 * n.u[0] + 1e-300);
  if (any) {
    double r = 0.0;
    for (size_t k = 0; k < n.size(); ++k) r += n.mass[k] * omega(k, n.rho[k], n.u[k]);
    radiated_ += r * dt;
  }
}

// kinetic work of the boundary's assigned accelerations: m vbar dt (d_n + d_n+1)/2
// (kick-drift-kick) or m vbar dt d_n (simple), vbar = (v_n + v_n+1)/2
void EnergyEquation::end_step(const Neutrals& n, double dt, bool kdk) {
  for (size_t k = 0; k < n.size(); ++k) {
    if (is_cloud(n.flag[k])) continue;
    const size_t id = size_t(n.id[k]);
    const double d_end = n.acc[k] - n.acc_gravity[k] - acc_free_[k];
    const double vbar = 0.5 * (bw_v_[id] + n.v[k]);
    boundary_work_ += n.mass[k] * vbar * dt * (kdk ? 0.5 * (bw_d_[id] + d_end) : bw_d_[id]);
  }
}

// Thermal fields at points of neutral density rho, temperature T, ion density rho_i and drift
// v_d (code units but T in K), as fd_thermal outputs them: the rates by term (W/m^3), Field's
// isobaric criterion with the magnetic force held fixed along the isobar (Gamma_AD / rho ~
// rho^{-5/2}, as fd_thermal), the flag and the growth time (yr).
void EnergyEquation::thermal_fields(const SphConfig& c, const std::vector<double>& rho,
                                    const std::vector<double>& T,
                                    const std::vector<double>& rho_i,
                                    const std::vector<double>& vd, Fields& out) {
  const CodeUnits& cu = c.code;
  const thermal::ThermalConfig& tc = c.thermal;
  const size_t n = rho.size();
  std::vector<double> line(n), gd(n), cr(n), ad(n), crit(n), unstable(n), growth(n);
  const double gad = c.gamma_ad * cu.gamma_ad;
  for (size_t k = 0; k < n; ++k) {
    const double r = rho[k] * cu.density;
    const double a = (tc.ad && c.drift)
                         ? thermal::ad_heating_si(gad, rho_i[k] * cu.density, r, vd[k] * cu.velocity)
                         : 0.0;
    const thermal::Rates rt = thermal::rates(r, T[k], a, tc);
    line[k] = rt.line, gd[k] = rt.gas_grain, cr[k] = rt.cr, ad[k] = rt.ad;
    const double base = ion_density(r / cu.density, c.ion_c, c.ion_c_prime) * r;
    auto om = [&](double rr, double tt) {
      const double ri = ion_density(rr / cu.density, c.ion_c, c.ion_c_prime) * rr;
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

std::vector<double> EnergyEquation::temperatures(const SphSolver& s) {
  const Neutrals& n = s.neutrals();
  std::vector<double> T(n.size());
  for (size_t k = 0; k < n.size(); ++k) T[k] = s.temperature_of(n.u[k]);
  return T;
}

// the thermal fields at the profile's ions: T from the neutrals' u (Neville, as B to the
// neutrals), the rates at the ion's neutral density, rho_i and drift
void EnergyEquation::add_profile_fields(const SphSolver& s, Profile& p) const {
  const SphConfig& c = s.config();
  const Neutrals& n = s.neutrals();
  const Ions& i = s.ions();
  std::vector<double> zi, rn, ri, vdi, Ti;
  for (size_t k = 0; k < i.size(); ++k) {
    if (i.flag[k] == std::uint8_t(Flag::Boundary) || i.z[k] < 0.0) continue;
    zi.push_back(i.z[k]), rn.push_back(i.rho_n[k]), ri.push_back(i.rho_i[k]);
    vdi.push_back(c.drift && is_cloud(i.flag[k]) ? i.vd[k] : 0.0);
  }
  const std::vector<double> Tn = temperatures(s);
  interpolate_from_nearest(zi, n.z, Tn, c.neville_points, Ti);
  thermal_fields(c, rn, Ti, ri, vdi, p.extra);
}

// T, u (J/kg) and the thermal fields of every neutral
void EnergyEquation::add_table_fields(const SphSolver& s, ParticleTable& t) const {
  const SphConfig& c = s.config();
  const Neutrals& n = s.neutrals();
  std::vector<double> T = temperatures(s), u(n.size());
  for (size_t k = 0; k < n.size(); ++k) u[k] = n.u[k] * c.code.velocity * c.code.velocity;
  thermal_fields(c, n.rho, T, n.rho_i, n.vd, t.extra);
  t.extra.insert(t.extra.begin() + 1, {"u_J_kg", u});
}

// energies per area in units of sigma_inf a^2 (code), all neutrals and non-boundary ions;
// energy_balance = E_total + radiated - boundary_work is constant for an exact scheme
void EnergyEquation::add_diagnostics(const SphSolver& s, Diagnostics& d) const {
  const SphConfig& c = s.config();
  const Neutrals& n = s.neutrals();
  const double e_unit = 1.0 / (c.sigma_inf * c.sound_speed * c.sound_speed);
  const LayerEnergy e = s.layer_energy(false);
  std::vector<double> zero{0.0}, Tc;
  const std::vector<double> Tn = temperatures(s);
  interpolate_from_nearest(zero, n.z, Tn, c.neville_points, Tc);
  double T_min = 0, T_max = 0;
  bool first = true;
  for (size_t k = 0; k < n.size(); ++k) {
    if (!is_cloud(n.flag[k])) continue;
    T_min = first ? Tn[k] : std::min(T_min, Tn[k]);
    T_max = first ? Tn[k] : std::max(T_max, Tn[k]);
    first = false;
  }
  Profile f;  // only its extra fields
  thermal_fields(c, n.rho, Tn, n.rho_i, n.vd, f.extra);
  const std::vector<double>& flags = *f.field("unstable");
  double unstable = 0;
  for (size_t k = 0; k < n.size(); ++k)
    if (is_cloud(n.flag[k]) && flags[k] > 0.5) ++unstable;
  d.values.insert(d.values.end(),
                  {{"T_c", Tc[0]},
                   {"T_min", T_min},
                   {"T_max", T_max},
                   {"unstable_neutrals_in_cloud", unstable},
                   {"E_kinetic", e.kinetic * e_unit},
                   {"E_thermal", e.thermal * e_unit},
                   {"E_grav", e.gravitational * e_unit},
                   {"E_magnetic", e.magnetic * e_unit},
                   {"E_total", e.total() * e_unit},
                   {"radiated", radiated_ * e_unit},
                   {"boundary_work", boundary_work_ * e_unit},
                   {"energy_balance", (e.total() + radiated_ - boundary_work_) * e_unit}});
}

void EnergyEquation::save(const Neutrals& n, SolverState& st) const {
  st.arrays.emplace_back("n_u", n.u);
  st.arrays.emplace_back("n_dudt", n.dudt);
  st.arrays.emplace_back("energy_acc_free", acc_free_);
  st.arrays.emplace_back("energy_scalars", std::vector<double>{radiated_, boundary_work_});
}

void EnergyEquation::restore(const SolverState& st, Neutrals& n) {
  const size_t nn = n.z.size();
  // throw, naming the array, for an isothermal snapshot, a wrong length or a non-finite value
  const auto& u = st.finite_array("n_u", nn);
  for (size_t k = 0; k < nn; ++k)
    if (!(u[k] > 0.0)) st.refuse("n_u", "holds a non-positive internal energy at " + std::to_string(k));
  const auto& dudt = st.finite_array("n_dudt", nn);
  const auto& acc_free = st.finite_array("energy_acc_free", nn);
  const auto& es = st.finite_array("energy_scalars", 2);
  n.u = u;
  n.dudt = dudt;
  acc_free_ = acc_free;
  radiated_ = es[0], boundary_work_ = es[1];
}

}  // namespace

std::unique_ptr<Thermodynamics> Thermodynamics::make(const SphConfig& c) {
  if (c.energy) return std::make_unique<EnergyEquation>();
  return std::make_unique<Isothermal>();
}

}  // namespace adl::sph
