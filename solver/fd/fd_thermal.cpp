#include "solver/fd/fd_thermal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/physics/cloud.hpp"

namespace adl {

FdThermalSolver::FdThermalSolver(const Params& params)
    : params_(params),
      fd_(FdConfig::from(params)),
      cfg_(thermal::ThermalConfig::from(params)),
      units_(params.tilde_units()) {
  // Initial temperature from the isothermal sound speed: a^2 = k T / (mu m_H).
  T0_ = params.real("sound_speed") * params.real("sound_speed") * params.real("mu_neutral") *
        si::m_H / si::k_B;
  T_.assign(fd_.profile().size(), T0_);
}

double FdThermalSolver::ad_heating(double rho, double vd) const {
  const double rho_i = layer::ion_density(rho, params_.real("ion_c"), params_.real("ion_c_prime"));
  return thermal::ad_heating_si(params_.real("gamma_ad"), rho_i, rho, vd);
}

FdThermalSolver::PointRates FdThermalSolver::point_rates(double rho, double T, double vd) const {
  PointRates pr;
  const double ad = ad_heating(rho, vd);
  pr.rates = thermal::rates(rho, T, ad, cfg_);
  // Perturbation along the isobar at a fixed magnetic force f = gamma rho_i rho v_d:
  // Gamma_AD = f^2 / (gamma rho_i rho), so Gamma_AD / rho ~ rho^{-5/2} (physics.md).
  const double C = params_.real("ion_c"), Cp = params_.real("ion_c_prime");
  const double base = layer::ion_density(rho, C, Cp) * rho;
  auto omega = [&](double r, double t) {
    return thermal::net_cooling_per_mass(r, t, ad * base / (layer::ion_density(r, C, Cp) * r), cfg_);
  };
  pr.criterion = thermal::isobaric_criterion(omega, rho, T);
  pr.growth_time_s = thermal::isobaric_growth_time(omega, rho, T, cfg_.specific_heat_p());
  return pr;
}

void FdThermalSolver::thermal_update(double dt_s) {
  const Profile p = fd_.profile();
  for (size_t i = 0; i < T_.size(); ++i) {
    const double rho = p.rho[i] * units_.density, vd = p.vd[i] * units_.vd;
    T_[i] = thermal::isobaric_step(T_[i], dt_s, rho, ad_heating(rho, vd), cfg_);
  }
}

void FdThermalSolver::advance_to(double t) {
  check_reachable(t);
  const double chunk = params_.real("fd_dt_max");
  while (fd_.time() < t - 1e-13 * std::max(1.0, t)) {
    const double t0 = fd_.time();
    const double t1 = std::min(t, t0 + chunk);
    fd_.advance_to(t1);
    thermal_update((fd_.time() - t0) * units_.time);  // Lie splitting, backward Euler in T
  }
}

Profile FdThermalSolver::profile() const {
  Profile p = fd_.profile();
  const size_t n = p.size();
  std::vector<double> line(n), gd(n), cr(n), ad(n), crit(n), unstable(n), growth(n);
  for (size_t i = 0; i < n; ++i) {
    const PointRates r = point_rates(p.rho[i] * units_.density, T_[i], p.vd[i] * units_.vd);
    line[i] = r.rates.line, gd[i] = r.rates.gas_grain, cr[i] = r.rates.cr, ad[i] = r.rates.ad;
    crit[i] = r.criterion;
    unstable[i] = r.criterion < 0.0 ? 1.0 : 0.0;
    growth[i] = std::isfinite(r.growth_time_s) ? r.growth_time_s / si::yr : 0.0;
  }
  p.extra = {{"T_K", T_},          {"Lambda_line_W_m3", line}, {"Lambda_gd_W_m3", gd},
             {"Gamma_CR_W_m3", cr}, {"Gamma_AD_W_m3", ad},      {"criterion", crit},
             {"unstable", unstable}, {"growth_time_yr", growth}};
  return p;
}

Diagnostics FdThermalSolver::diagnostics() const {
  Diagnostics d = fd_.diagnostics();
  const Profile p = profile();
  const auto& T = *p.field("T_K");
  const auto& unstable = *p.field("unstable");
  double T_min = T[0], T_max = T[0];
  double first_unstable_z = -1.0;
  long count = 0;
  for (size_t i = 0; i < T.size(); ++i) {
    T_min = std::min(T_min, T[i]);
    T_max = std::max(T_max, T[i]);
    if (unstable[i] > 0.5 && p.z[i] <= layer::cloud_edge_tilde(params_)) {
      ++count;
      if (first_unstable_z < 0) first_unstable_z = p.z[i];
    }
  }
  d.values.push_back({"T_c", T[0]});
  d.values.push_back({"T_min", T_min});
  d.values.push_back({"T_max", T_max});
  d.values.push_back({"unstable_points_in_cloud", double(count)});
  d.values.push_back({"innermost_unstable_z", first_unstable_z});
  return d;
}

SolverState FdThermalSolver::snapshot() const {
  SolverState st = fd_.snapshot();
  st.arrays.push_back({"T_K", T_});
  return st;
}

void FdThermalSolver::restore(const SolverState& st) {
  const auto& T = st.array("T_K");  // throws naming it for an isothermal snapshot
  if (T.size() != T_.size())
    throw std::runtime_error("fd snapshot temperature has the wrong number of points");
  for (size_t k = 0; k < T.size(); ++k)
    if (!(T[k] > 0.0) || !std::isfinite(T[k]))
      st.refuse("T_K", "holds a non-positive or non-finite temperature at " + std::to_string(k));
  fd_.restore(st);
  T_ = T;
}

void FdThermalSolver::update_parameters(const Params& p, const std::vector<std::string>& names) {
  // The heating and cooling read params_, the dynamics fd_: both take the same changes (a
  // parameter that acts on restart keeps its old value in both).
  std::vector<std::string> to_fd;
  for (const auto& name : names) {
    params_.set(name, p.real(name));
    if (find_param(name)->group != "thermal") to_fd.push_back(name);
  }
  fd_.update_parameters(p, to_fd);
  cfg_ = thermal::ThermalConfig::from(params_);
}

}  // namespace adl
