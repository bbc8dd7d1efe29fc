// The energy equation in the two-fluid SPH layer (issue 8; solver/sph/energy.hpp wired into
// SphSolver): the adiabatic layer holds its equilibrium, the energy budget K + U + W + M closes
// (with the boundary's work booked) with and without cooling, and the paper layer with heating
// and cooling on settles at the thermal balance without the cooling setting the step.
// Measured values in docs/thermal.md, "Energy equation in the SPH run".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "solver/physics/thermal.hpp"
#include "solver/sph/sph_solver.hpp"

using namespace adl;

namespace {

constexpr double kEquilibriumDensityTol = 1e-2;  // issue 3: central density within 1%
constexpr double kAdiabaticTol = 1e-2;    // max |u/u0 - (rho/rho0)^(gamma-1)|, |z| < kInteriorZ
constexpr double kInteriorZ = 3.0;        // z_inf: inside it the flow stays smooth
// The adiabatic budget closes only to the spatial discretisation: the drag force of the SPH
// drift is not the exact derivative of M = sum B^2/(2 mu0) m/rho_i, so the error is
// O(1/N) and independent of the step (measured 0.446 at C = 0.1 against 0.464 at C = 0.3,
// N = 400; 0.065 with alpha0 = 0.05). Measured 1.11, 0.464, 0.216 of max K at N = 200, 400, 800.
constexpr double kBudgetTol = 0.6;        // budget error / max kinetic energy, N = 400
constexpr double kBudgetFallTol = 0.6;    // error(N = 800) / error(N = 400) (measured 0.48)
constexpr double kCoolingBudgetTol = 3e-3;  // (dE_total - W_bnd + radiated) / radiated
constexpr double kBalanceTol = 2e-2;      // T_c against the root finder's balance (measured 7e-3)
// Steps with heating and cooling on against the isothermal run: the implicit cooling never
// enters the step, but the layer cooled from 25 K to 10 K contracts (rho_c~ 0.76 against 0.52
// at t~ = 0.3) and the magnetosonic term h/c_ms shortens: measured 71 against 62 steps.
constexpr double kStepsFactor = 1.25;

Params thermal_params(long n) {
  Params p;
  p.set("sph_particles", double(n));
  p.set("energy_equation", 1.0);
  return p;
}

void all_terms(Params& p, bool on) {
  for (const char* k : {"line_cooling", "gas_grain_cooling", "cr_heating", "ad_heating"})
    p.set(k, on ? 1.0 : 0.0);
}

double t_dyn_tilde(const sph::SphSolver& s) {
  const auto& c = s.config();
  return c.sound_speed / (2.0 * si::pi * c.sigma_inf) * c.code.time / c.tilde.time;
}

}  // namespace

TEST(SphThermal, AdiabaticLayerHoldsEquilibrium) {
  Params p = thermal_params(400);
  all_terms(p, false);
  p.set("sph_drift", 0.0);
  p.set("sph_courant", 0.3);
  sph::SphSolver s(p);
  const auto& c = s.config();
  const double t_cross = c.z_inf / c.sound_speed * c.code.time / c.tilde.time;
  const Diagnostics d0 = s.diagnostics();
  std::map<long, std::pair<double, double>> start;  // id -> (rho0, u0)
  for (size_t k = 0; k < s.neutrals().size(); ++k)
    start[s.neutrals().id[k]] = {s.neutrals().rho[k], s.neutrals().u[k]};
  const double gamma = c.thermal.gamma;
  double worst = 0.0, worst_adiabat = 0.0, worst_u = 0.0, worst_edge = 0.0;
  for (int k = 1; k <= 6; ++k) {
    s.advance_to(3.0 * t_cross * k / 6);
    worst = std::max(worst, std::abs(s.diagnostics().get("rho_c") / d0.get("rho_c") - 1.0));
    const auto& n = s.neutrals();
    for (size_t j = 0; j < n.size(); ++j) {
      if (!sph::is_cloud(n.flag[j])) continue;
      const auto [r0, u0] = start[n.id[j]];
      const double e = std::abs(n.u[j] / u0 - std::pow(n.rho[j] / r0, gamma - 1.0));
      if (std::abs(n.z[j]) > kInteriorZ * c.z_inf) {  // the edge: viscous heating allowed
        worst_edge = std::max(worst_edge, e);
        continue;
      }
      worst_u = std::max(worst_u, std::abs(n.u[j] / u0 - 1.0));
      worst_adiabat = std::max(worst_adiabat, e);
    }
  }
  const Diagnostics d = s.diagnostics();
  std::printf("adiabatic layer, 3 sound-crossing times (t~ = %.3f, %ld steps): max |rho_c/rho_c0 - 1| "
              "= %.2e, |z| < %.1f z_inf: max |u/u0 - 1| = %.2e, max |u/u0 - (rho/rho0)^(g-1)| = %.2e (beyond: "
              "%.2e), T_c = %.3f K, com z~ = %.2e\n",
              s.time(), d.steps, worst, kInteriorZ, worst_u, worst_adiabat, worst_edge, d.get("T_c"),
              d.get("com_z"));
  EXPECT_LT(worst, kEquilibriumDensityTol);
  EXPECT_LT(worst_adiabat, kAdiabaticTol);
  EXPECT_LT(std::abs(d.get("com_z")), 1e-6);
  // T = u [v]^2 / c_v with u = a^2/(gamma-1): the isothermal T = mu m_H a^2 / k_B
  const double T_iso = p.real("sound_speed") * p.real("sound_speed") * p.real("mu_neutral") *
                       si::m_H / si::k_B;
  EXPECT_NEAR(d0.get("T_c") / T_iso, 1.0, 1e-9);
}

namespace {

struct BudgetRun {
  double max_err = 0, max_err_no_bw = 0, max_kinetic = 0, radiated = 0, dE = 0, dbw = 0;
  long steps = 0;
};

// The breathing layer: u x 1.2 after the relaxation, drift off, gravity on.
BudgetRun breathing(long n, bool cooling, double dyn_times) {
  Params p = thermal_params(n);
  all_terms(p, false);
  if (cooling) p.set("line_cooling", 1.0), p.set("gas_grain_cooling", 1.0);
  p.set("sph_drift", 0.0);
  p.set("sph_courant", 0.3);
  sph::SphConfig cfg = sph::SphConfig::from(p);
  cfg.initial_u_factor = 1.2;
  sph::SphSolver s(cfg);
  const double t_end = dyn_times * t_dyn_tilde(s);
  const Diagnostics d0 = s.diagnostics();
  const double e0 = d0.get("energy_balance"), E0 = d0.get("E_total");
  BudgetRun r;
  const int chunks = 40;
  for (int k = 1; k <= chunks; ++k) {
    s.advance_to(t_end * k / chunks);
    const Diagnostics d = s.diagnostics();
    r.max_err = std::max(r.max_err, std::abs(d.get("energy_balance") - e0));
    r.max_err_no_bw = std::max(r.max_err_no_bw,
                               std::abs(d.get("E_total") + d.get("radiated") - E0));
    r.max_kinetic = std::max(r.max_kinetic, d.get("E_kinetic"));
  }
  const Diagnostics d = s.diagnostics();
  r.radiated = d.get("radiated");
  r.dE = d.get("E_total") - E0;
  r.dbw = d.get("boundary_work");
  r.steps = d.steps;
  return r;
}

}  // namespace

TEST(SphThermal, EnergyBudgetClosesAdiabatic) {
  std::map<long, double> err;
  for (long n : {200L, 400L, 800L}) {
    const BudgetRun r = breathing(n, false, 4.0);
    std::printf("budget, adiabatic breathing, N = %ld, 4 t_dyn (%ld steps): max |E + radiated - "
                "W_bnd - E0| = %.3e, without the boundary work %.3e, max K = %.3e (sigma_inf a^2); "
                "ratio %.3e (%.3e)\n",
                n, r.steps, r.max_err, r.max_err_no_bw, r.max_kinetic, r.max_err / r.max_kinetic,
                r.max_err_no_bw / r.max_kinetic);
    err[n] = r.max_err;
    if (n == 400) {
      EXPECT_LT(r.max_err / r.max_kinetic, kBudgetTol);
    }
  }
  EXPECT_LT(err[800] / err[400], kBudgetFallTol);
  EXPECT_LT(err[400] / err[200], kBudgetFallTol);
}

TEST(SphThermal, EnergyBudgetClosesWithCooling) {
  const BudgetRun r = breathing(400, true, 4.0);
  const double err = (r.dE - r.dbw + r.radiated) / r.radiated;
  std::printf("budget with line + gas-grain cooling, N = 400, 4 t_dyn (%ld steps): dE = %.4e, "
              "boundary work = %.4e, radiated = %.4e (sigma_inf a^2): (dE - W_bnd + radiated) / "
              "radiated = %.3e; max K = %.3e\n",
              r.steps, r.dE, r.dbw, r.radiated, err, r.max_kinetic);
  EXPECT_GT(r.radiated, 0.0);
  EXPECT_LT(std::abs(err), kCoolingBudgetTol);
}

TEST(SphThermal, PaperLayerSettlesAtThermalBalance) {
  const double t_end = 0.3;
  Params iso;
  iso.set("sph_particles", 400.0);
  sph::SphSolver s_iso(iso);
  s_iso.advance_to(t_end);
  Params p = thermal_params(400);
  sph::SphSolver s(p);
  s.advance_to(t_end);
  const Diagnostics d = s.diagnostics();
  const auto& n = s.neutrals();
  bool finite = true;
  for (size_t k = 0; k < n.size(); ++k) {
    const double T = s.temperature_of(n.u[k]);
    if (!(T > 0.0) || !std::isfinite(T)) finite = false;
  }
  // the balance at the centre's density: all terms but the ambipolar one (v_d = 0 there)
  thermal::ThermalConfig tc = s.config().thermal;
  tc.ad = false;
  const double rho_c_si = d.get("rho_c") * s.config().tilde.density;
  const double T_bal = thermal::equilibrium_temperature(tc.n_of_rho(rho_c_si), tc);
  thermal::ThermalConfig lines = tc;
  lines.gas_grain = false;
  const double T_cr_line = thermal::equilibrium_temperature(tc.n_of_rho(rho_c_si), lines);
  std::printf("paper layer, heating + cooling, N = 400, t~ = %.2f: %ld steps (isothermal %ld), "
              "T_c = %.3f K, balance at n_c = %.3e cm^-3: %.3f K (CR / lines alone %.3f K), "
              "T_min %.3f T_max %.3f K, rho_c~ %.4f (isothermal %.4f), unstable cloud neutrals %g\n",
              s.time(), d.steps, s_iso.steps(), d.get("T_c"), tc.n_of_rho(rho_c_si), T_bal,
              T_cr_line, d.get("T_min"), d.get("T_max"), d.get("rho_c"),
              s_iso.diagnostics().get("rho_c"), d.get("unstable_neutrals_in_cloud"));
  EXPECT_TRUE(finite);
  EXPECT_NEAR(d.get("T_c") / T_bal, 1.0, kBalanceTol);
  EXPECT_LE(double(d.steps), kStepsFactor * double(s_iso.steps()));
  EXPECT_EQ(d.limiter.find("cool"), std::string::npos);
  const Profile prof = s.profile();
  ASSERT_NE(prof.field("T_K"), nullptr);
  EXPECT_EQ(prof.field("T_K")->size(), prof.z.size());
}

TEST(SphThermal, RestartContinuesBitForBit) {
  Params p = thermal_params(200);
  sph::SphSolver a(p);
  a.advance_to(0.1);
  const SolverState st = a.snapshot();
  a.advance_to(0.2);
  sph::SphSolver b(p);
  b.restore(st);
  b.advance_to(0.2);
  EXPECT_EQ(a.neutrals().u, b.neutrals().u);
  EXPECT_EQ(a.neutrals().z, b.neutrals().z);
  EXPECT_EQ(a.radiated(), b.radiated());
  EXPECT_EQ(a.boundary_work(), b.boundary_work());
}
