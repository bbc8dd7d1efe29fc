// The isobaric energy equation on the quasi-static layer (Nejad-Asghar 2007 approach).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/fd/fd_thermal.hpp"

using namespace adl;

namespace {
Params thermal_params() {
  Params p;
  p.set("energy_equation", 1.0);
  p.set("fd_points", 400.0);
  return p;
}
}  // namespace

TEST(FdThermal, StartsAtTheSoundSpeedTemperature) {
  FdThermalSolver s(thermal_params());
  // a = 300 m/s, mu = 2.3: T = mu m_H a^2 / k_B = 25.09 K.
  EXPECT_NEAR(s.initial_temperature(), 25.09, 0.01);
  for (double T : s.temperature()) EXPECT_EQ(T, s.initial_temperature());
}

TEST(FdThermal, EachPointRelaxesToItsLocalBalanceWithoutAmbipolarHeating) {
  Params p = thermal_params();
  p.set("ad_heating", 0.0);
  p.set("gas_grain_cooling", 0.0);
  FdThermalSolver s(p);
  // Without gas-grain coupling the thermal time at the dense centre is ~8e4 yr (c_p T over the
  // cosmic-ray heating per mass): t~ = 10 = 5.4e5 yr is several thermal times everywhere.
  s.advance_to(10.0);
  const Profile pr = s.profile();
  const thermal::ThermalConfig c = thermal::ThermalConfig::from(p);
  const double rho_unit = p.tilde_units().density;
  int checked = 0;
  for (size_t i = 0; i < pr.size(); i += 20) {
    if (pr.z[i] > 9.0) break;  // the cloud, |z| <= 4.5 z_inf
    const double n = c.n_of_rho(pr.rho[i] * rho_unit);
    const double T_eq = thermal::equilibrium_temperature(n, c);
    EXPECT_NEAR((*pr.field("T_K"))[i] / T_eq, 1.0, 1e-2) << "z~ = " << pr.z[i];
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST(FdThermal, OuterLayerUnstableInsideStable) {
  // physics.md / Nejad-Asghar (2007): AD heating makes the outer parts of the layer
  // isobarically unstable while the dense inside stays stable.
  FdThermalSolver s(thermal_params());
  s.advance_to(1.0);
  const Profile pr = s.profile();
  const auto& unstable = *pr.field("unstable");
  EXPECT_EQ(unstable[0], 0.0) << "the mid-plane must be stable";
  const Diagnostics d = s.diagnostics();
  std::printf("t~ = 1: %g unstable points in the cloud, innermost at z~ = %.2f, T_c = %.2f K\n",
              d.get("unstable_points_in_cloud"), d.get("innermost_unstable_z"), d.get("T_c"));
  EXPECT_GT(d.get("unstable_points_in_cloud"), 0.0);
  EXPECT_GT(d.get("innermost_unstable_z"), 1.5 * 2.0);  // nothing inside 1.5 z_inf (z_inf = 2)
  for (size_t i = 0; i < pr.size(); ++i)
    if (unstable[i] > 0.5) EXPECT_GT((*pr.field("growth_time_yr"))[i], 0.0);
}

TEST(FdThermal, HeatingTermsAreSwitchable) {
  Params p = thermal_params();
  p.set("ad_heating", 0.0);
  FdThermalSolver s(p);
  s.advance_to(0.1);
  const Profile pr = s.profile();
  for (double v : *pr.field("Gamma_AD_W_m3")) EXPECT_EQ(v, 0.0);
  for (double v : *pr.field("Gamma_CR_W_m3")) EXPECT_GT(v, 0.0);
}

TEST(FdThermal, SnapshotCarriesTheTemperature) {
  FdThermalSolver a(thermal_params());
  a.advance_to(0.5);
  const SolverState st = a.snapshot();
  FdThermalSolver b(thermal_params());
  b.restore(st);
  a.advance_to(1.0);
  b.advance_to(1.0);
  EXPECT_EQ(a.temperature(), b.temperature());
  FdSolver isothermal(FdConfig::from(thermal_params()));
  EXPECT_THROW(b.restore(isothermal.snapshot()), std::runtime_error);  // no T_K in it
}
