#pragma once
// The energy equation on the quasi-static layer, after Nejad-Asghar (2007): the
// isothermal dynamics of the finite-difference solver (eqs. 16-19) carries each
// Lagrangian element, and on top of it the isobaric energy equation
//   c_p dT/dt = -Omega(rho, T)        (eq. 28 at constant pressure)
// is evolved per grid point with the net cooling function of solver/physics/thermal
// (ambipolar heating from the same v_d the dynamics uses). Implicit per point, so the
// thermal update is stable for any step and never limits the time step; coupled to the
// dynamics by operator splitting every fd_dt_max. Diagnostics: T, rates by term, Field's
// isobaric criterion and the growth time at every point.
#include <vector>

#include "solver/fd/fd_solver.hpp"
#include "solver/physics/thermal.hpp"

namespace adl {

class FdThermalSolver final : public Solver {
 public:
  explicit FdThermalSolver(const Params& params);
  std::string name() const override { return "fd"; }
  void advance_to(double t_tilde) override;
  void check_reachable(double t_tilde) const override { fd_.check_reachable(t_tilde); }
  double time() const override { return fd_.time(); }
  // The fd profile plus extra fields: T_K, Lambda_line_W_m3, Lambda_gd_W_m3, Gamma_CR_W_m3,
  // Gamma_AD_W_m3, criterion (d(Omega/T)/dT at constant p, W/(kg K^2)), unstable (0/1),
  // growth_time_yr.
  Profile profile() const override;
  Diagnostics diagnostics() const override;
  SolverState snapshot() const override;
  void restore(const SolverState& state) override;
  // Mid-run changes: the parameters whose mid-run column lists this solver.
  void update_parameters(const Params& params, const std::vector<std::string>& names) override;
  const std::vector<double>& temperature() const { return T_; }
  double initial_temperature() const { return T0_; }

 private:
  struct PointRates {
    thermal::Rates rates;
    double criterion, growth_time_s;
  };
  double ad_heating(double rho_si, double vd_si) const;
  PointRates point_rates(double rho_si, double T, double vd_si) const;
  void thermal_update(double dt_s);

  Params params_;
  FdSolver fd_;
  thermal::ThermalConfig cfg_;
  TildeUnits units_;
  double T0_;
  std::vector<double> T_;
};

}  // namespace adl
