// Heating, cooling and thermal instability (physics.md; paper eq. 28).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/core/params.hpp"
#include "solver/physics/thermal.hpp"
#include "solver/core/units.hpp"

using namespace adl;
using namespace adl::thermal;

namespace {
ThermalConfig lines_and_cosmic_rays_only() {
  ThermalConfig c = ThermalConfig::from(Params());
  c.gas_grain = false;
  c.ad = false;
  return c;
}
}  // namespace

TEST(Thermal, DefaultsComeFromTheParameterTable) {
  const ThermalConfig c = ThermalConfig::from(Params());
  EXPECT_EQ(c.zeta, 3e-17);
  EXPECT_EQ(c.table.size(), 7u);
  EXPECT_EQ(c.table[2].alpha, 1.1e-24);
  EXPECT_EQ(c.table[2].beta, 2.4);
  EXPECT_FALSE(Params().boolean("energy_equation"));  // isothermal by default
}

TEST(Thermal, CosmicRayBalanceGivesTenAndTwelveKelvin) {
  // physics.md: Gamma_CR against line cooling alone gives about 10 K at n = 1e3 and 12 K at 1e4.
  const ThermalConfig c = lines_and_cosmic_rays_only();
  const double T3 = equilibrium_temperature(1e3, c), T4 = equilibrium_temperature(1e4, c);
  std::printf("T_eq(1e3) = %.3f K, T_eq(1e4) = %.3f K\n", T3, T4);
  EXPECT_NEAR(T3, 10.0, 1.0);
  EXPECT_NEAR(T4, 12.0, 0.5);
  // The root finder against the closed form at a table density: T = 10 K (Gamma/alpha)^{1/beta}.
  for (const auto& e : c.table) {
    const double n = std::pow(10.0, e.log_n);
    const double closed = 10.0 * std::pow(cr_heating_cgs(n, c) / e.alpha, 1.0 / e.beta);
    if (closed < 1.0 || closed > 1e4) continue;
    EXPECT_NEAR(equilibrium_temperature(n, c) / closed, 1.0, 1e-10) << "n = " << n;
  }
}

TEST(Thermal, LineCoolingInterpolatesInLogDensity) {
  const ThermalConfig c = ThermalConfig::from(Params());
  EXPECT_DOUBLE_EQ(line_cooling_cgs(1e4, 10.0, c), 5.6e-24);  // table node, T = 10 K
  EXPECT_DOUBLE_EQ(line_cooling_cgs(1e4, 20.0, c), 5.6e-24 * std::pow(2.0, 2.7));
  const double mid = line_cooling_cgs(std::pow(10.0, 3.5), 10.0, c);
  EXPECT_NEAR(mid, std::sqrt(1.1e-24 * 5.6e-24), 1e-30);  // geometric mean in log-log
  EXPECT_NEAR(line_cooling_cgs(1.0, 10.0, c), 6.3e-26 * 1e-4, 1e-40);  // below: ~ n^2
}

TEST(Thermal, AmbipolarHeatingIsDragTimesDrift) {
  const double gamma = 3.5e10, rho_i = 9.78e-22, rho = 1.7e-14, vd = 20.0;
  const double drag = gamma * rho_i * rho * vd;  // eq. (1)
  EXPECT_DOUBLE_EQ(ad_heating_si(gamma, rho_i, rho, vd), drag * vd);
}

TEST(Thermal, CosmicRayHeatingScalesWithZeta) {
  ThermalConfig c = ThermalConfig::from(Params());
  const double h1 = cr_heating_cgs(1e3, c);
  c.zeta *= 2;
  EXPECT_DOUBLE_EQ(cr_heating_cgs(1e3, c), 2 * h1);
}

TEST(Thermal, IsobaricCriterionOnPowerLaws) {
  // Omega = rho^a T^b at constant pressure scales as T^(b - a - 1): unstable iff b < a + 1,
  // with d(Omega/T)/dT = (b - a - 1) Omega / T^2 exactly.
  const double rho = 2.0, T = 15.0;
  for (double a : {-2.5, 0.0, 1.0})
    for (double b : {-1.0, 0.5, 2.0, 3.8}) {
      auto omega = [&](double r, double t) { return std::pow(r, a) * std::pow(t, b); };
      const double d = isobaric_criterion(omega, rho, T);
      const double exact = (b - a - 1.0) * omega(rho, T) / (T * T);
      if (b == a + 1.0) {  // marginal: Omega/T independent of T along the isobar
        EXPECT_NEAR(d, 0.0, 1e-8 * omega(rho, T) / (T * T));
        continue;
      }
      EXPECT_NEAR(d / exact, 1.0, 1e-6) << "a = " << a << " b = " << b;
      EXPECT_EQ(d < 0.0, b < a + 1.0) << "a = " << a << " b = " << b;
      EXPECT_EQ(std::isinf(isobaric_growth_time(omega, rho, T, 1.0)), !(b < a + 1.0));
    }
}

TEST(Thermal, AmbipolarHeatingDestabilisesWhereItIsLarge) {
  // physics.md: with Gamma_AD / rho ~ rho^{-5/2} the criterion is met where AD heating is a
  // sizeable share of the cooling. At the n = 1e4 balance (lines + cosmic rays) along the
  // isobar, Omega/T ~ L T^2 - G_CR T^-1 - k L T^{3/2} with L = G_CR: d/dT ~ 3 - 1.5 k,
  // so AD heating k times the line cooling destabilises when k > 2.
  ThermalConfig c = lines_and_cosmic_rays_only();
  c.ad = true;
  const double n = 1e4, rho = n * 1e6 * c.mu * si::m_H;
  const double T = equilibrium_temperature(n, c);
  const double cooling = rates(rho, T, 0.0, c).line;
  auto with_ad = [&](double k) {
    return [=, &c](double r, double t) {
      const double ad = k * cooling * (r / rho) * std::pow(r / rho, -2.5);  // per mass ~ rho^-5/2
      return net_cooling_per_mass(r, t, ad, c);
    };
  };
  for (double k : {0.0, 1.0, 4.0, 8.0}) {
    const double scaled = isobaric_criterion(with_ad(k), rho, T) * T * T * rho / cooling;
    EXPECT_NEAR(scaled, 3.0 - 1.5 * k, 0.1) << "k = " << k;  // line exponent ~3 along the isobar
  }
  EXPECT_GT(isobaric_criterion(with_ad(1.0), rho, T), 0.0);  // small AD share: stable
  EXPECT_LT(isobaric_criterion(with_ad(4.0), rho, T), 0.0);  // large AD share: unstable
}

TEST(Thermal, ImplicitStepIsStableForAnyStep) {
  const ThermalConfig c = lines_and_cosmic_rays_only();
  const double n = 1e4, rho = n * 1e6 * c.mu * si::m_H;
  const double T_eq = equilibrium_temperature(n, c);
  // A huge step lands on the equilibrium, from above and below.
  // (The thermal time c_p T / Omega is ~1e13 s here; dt = 1e30 s is "for ever".)
  EXPECT_NEAR(isobaric_step(40.0, 1e30, rho, 0.0, c) / T_eq, 1.0, 1e-9);
  EXPECT_NEAR(isobaric_step(3.0, 1e30, rho, 0.0, c) / T_eq, 1.0, 1e-9);
  // A small step agrees with explicit Euler to first order in dt.
  const double T0 = 20.0, cp = c.specific_heat_p();
  const double rate = -net_cooling_per_mass(rho, T0, 0.0, c) / cp;  // K/s
  const double dt = 1e-4 * T0 / std::abs(rate);
  EXPECT_NEAR((isobaric_step(T0, dt, rho, 0.0, c) - T0) / (rate * dt), 1.0, 1e-3);
}
