// The linear theory of the layer (solver/linear, docs/linear.md): Ledoux's marginal mode,
// the thin-sheet limit, convergence in z, the field's stabilisation and the drift.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/linear/linear_layer.hpp"

namespace {
using namespace adl::linear;

LayerModel model(double alpha0) {
  LayerModel m;
  m.alpha0 = alpha0;
  return m;
}
LinearOptions cells(int nz) {
  LinearOptions o;
  o.nz = nz;
  return o;
}
double tau_s(const LayerModel& m, double kz, Parity p, Flux f, int nz) {
  return m.tau * growth_rate(m, kz / m.z_inf(), p, f, cells(nz));
}

// Ledoux (1951): the isothermal sheet's even mode is marginal at k z_inf = 1 exactly.
constexpr double kLedouxTol = 1e-4;  // nz = 100: second order, measured 2.2e-5
TEST(LinearLedoux, MarginalModeAtKzinfOne) {
  const Dispersion d = dispersion(model(0), Parity::Even, Flux::Frozen, 0.6, 1.4, 5, cells(100));
  EXPECT_NEAR(d.k_marginal, 1.0, kLedouxTol);
}

TEST(LinearLedoux, UnstableBelowStableAbove) {
  const LayerModel m = model(0);
  for (double kz : {0.1, 0.5, 0.9, 0.99}) EXPECT_GT(tau_s(m, kz, Parity::Even, Flux::Frozen, 100), 0.05) << kz;
  for (double kz : {1.01, 1.5, 3.0}) EXPECT_LT(tau_s(m, kz, Parity::Even, Flux::Frozen, 100), 1e-9) << kz;
}

// The marginal eigenfunction is drho ~ sech^3(z/z_inf) (dPhi ~ sech, drho = -rho0 dPhi);
// near k = 1 the growing mode approaches it with an error O(tau^2 s^2).
constexpr double kLedouxShapeTol = 5e-3;
TEST(LinearLedoux, EigenfunctionNearMarginalIsSechCubed) {
  const Mode mode = fastest_mode(model(0), 0.999, Parity::Even, Flux::Frozen, cells(200));
  ASSERT_GT(mode.growth_rate, 0.0);
  for (size_t j = 0; j < mode.z.size(); ++j)
    EXPECT_NEAR(mode.drho[j], std::pow(1.0 / std::cosh(mode.z[j]), 3), kLedouxShapeTol) << mode.z[j];
}

// An independent solution of the alpha0 = 0 problem by shooting (z_inf = 1). Without a field
// the flow is potential: v = -grad h / (tau^2 s), h = r + phi, and with sigma2 = tau^2 s^2
//   h'' = -(rho0'/rho0) h' + k^2 h + sigma2 (h - phi),   phi'' = k^2 phi + 2 rho0 (h - phi),
// even at z = 0 (h' = phi' = 0). At Z (rho0 ~ 0, rho0'/rho0 -> -2): phi ~ exp(-kz), and h has
// exp(lambda z), lambda = 1 +- sqrt(1 + k^2 + sigma2), plus the part forced by phi; the
// physical mode has no exp(lambda_+ z). sigma2 is the root of that 2x2 condition.
struct ShootingState {
  double h, dh, phi, dphi;
};
ShootingState shoot(double k, double sigma2, double h0, double phi0, double Z) {
  auto rhs = [&](double z, const ShootingState& y) {
    const double rho = 1 / (std::cosh(z) * std::cosh(z)), dl = -2 * std::tanh(z);
    return ShootingState{y.dh, -dl * y.dh + k * k * y.h + sigma2 * (y.h - y.phi), y.dphi,
                         k * k * y.phi + 2 * rho * (y.h - y.phi)};
  };
  auto axpy = [](const ShootingState& y, double a, const ShootingState& d) {
    return ShootingState{y.h + a * d.h, y.dh + a * d.dh, y.phi + a * d.phi, y.dphi + a * d.dphi};
  };
  ShootingState y{h0, 0, phi0, 0};
  const int n = 16000;
  const double dz = Z / n;
  for (int i = 0; i < n; ++i) {  // RK4
    const double z = i * dz;
    const ShootingState k1 = rhs(z, y), k2 = rhs(z + dz / 2, axpy(y, dz / 2, k1));
    const ShootingState k3 = rhs(z + dz / 2, axpy(y, dz / 2, k2)), k4 = rhs(z + dz, axpy(y, dz, k3));
    y = ShootingState{y.h + dz / 6 * (k1.h + 2 * k2.h + 2 * k3.h + k4.h),
                      y.dh + dz / 6 * (k1.dh + 2 * k2.dh + 2 * k3.dh + k4.dh),
                      y.phi + dz / 6 * (k1.phi + 2 * k2.phi + 2 * k3.phi + k4.phi),
                      y.dphi + dz / 6 * (k1.dphi + 2 * k2.dphi + 2 * k3.dphi + k4.dphi)};
  }
  return y;
}
double shooting_condition(double k, double sigma2) {
  const double Z = 8, lm = 1 - std::sqrt(1 + k * k + sigma2);
  double row[2][2];
  for (int c = 0; c < 2; ++c) {
    const ShootingState y = shoot(k, sigma2, c == 0, c == 1, Z);
    const double hp = -sigma2 * y.phi / (2 * k - sigma2);  // h forced by phi ~ exp(-kz)
    row[0][c] = y.dphi + k * y.phi;
    row[1][c] = (y.dh + k * hp) - lm * (y.h - hp);
  }
  return row[0][0] * row[1][1] - row[0][1] * row[1][0];
}
double shooting_sigma2(double k, double guess) {
  double a = guess, b = guess * 1.01, fa = shooting_condition(k, a), fb = shooting_condition(k, b);
  for (int it = 0; it < 40 && std::abs(b - a) > 1e-13; ++it) {  // secant
    const double c = b - fb * (b - a) / (fb - fa);
    a = b, fa = fb, b = c, fb = shooting_condition(k, b);
  }
  return b;
}

constexpr double kShootingTol = 3e-5;  // relative, tau^2 s^2 at nz = 200 against shooting
TEST(LinearLedoux, AgreesWithShooting) {
  const LayerModel m = model(0);
  for (double k : {0.2, 0.5, 0.8}) {
    const double ts = tau_s(m, k, Parity::Even, Flux::Frozen, 200);
    EXPECT_NEAR(shooting_sigma2(k, ts * ts) / (ts * ts), 1.0, kShootingTol) << k;
  }
}

// Kink modes of the unmagnetised and of the frozen-flux layer do not grow.
constexpr double kStableFloor = 1e-9;  // 1/t_dyn: round-off of the neutral modes
TEST(LinearLedoux, KinkModesStable) {
  for (double alpha0 : {0.0, 1.0})
    for (double kz : {0.05, 0.5, 1.0, 2.0})
      EXPECT_LT(tau_s(model(alpha0), kz, Parity::Odd, Flux::Frozen, 60), kStableFloor)
          << alpha0 << " " << kz;
}

// The fastest growing mode of the isothermal sheet converges in nz (numbers in docs/linear.md).
constexpr double kFastestKTol = 2e-4;  // k z_inf between nz = 60 and 120
constexpr double kFastestSTol = 5e-5;  // tau s between nz = 60 and 120
TEST(LinearLedoux, FastestModeConverges) {
  const Dispersion a = dispersion(model(0), Parity::Even, Flux::Frozen, 0.3, 0.7, 3, cells(60));
  const Dispersion b = dispersion(model(0), Parity::Even, Flux::Frozen, 0.3, 0.7, 3, cells(120));
  EXPECT_NEAR(a.k_fastest, b.k_fastest, kFastestKTol);
  EXPECT_NEAR(a.s_fastest * 0.156021, b.s_fastest * 0.156021, kFastestSTol);
  EXPECT_GT(b.k_fastest, 0.3);
  EXPECT_LT(b.k_fastest, 0.7);
}

// Thin sheet: tau^2 s^2 = 2 k - (c_eff^2 + J) k^2 + O(k^3), with 2 pi G Sigma = 1 * 2,
// c_eff^2 = dPi/dSigma = (1 + alpha0)(1 + 4 alpha0)/(1 + 2 alpha0) (frozen flux, vertical
// balance kept) and J = int int rho0(z) |z - z'| drho(z') dz dz' the finite thickness's
// correction to the gravity (drho per unit column of the compressed layer, docs/linear.md).
double thin_sheet_k2_coefficient(double a) {
  const double zi = 1 + a, c2 = (1 + a) * (1 + 4 * a) / (1 + 2 * a);
  const int n = 40001;
  const double L = 40 * zi, h = 2 * L / (n - 1);
  double J = 0;
  for (int i = 0; i < n; ++i) {
    const double z = -L + i * h, x = std::abs(z / zi);
    const double rho = 1 / (std::cosh(x) * std::cosh(x)) / (1 + a);
    const double drho = 0.5 * (2 * (1 + a) / (1 + 2 * a) * rho - z * rho * 2 / zi * std::tanh(z / zi) / (1 + 2 * a));
    const double inner = 2 * zi * zi * (x + std::log1p(std::exp(-2 * x))) / (1 + a);  // int rho0 |z-z'|
    J += inner * drho * h;
  }
  return c2 + J;
}

constexpr double kThinSheetTol = 0.03;  // relative error of the k^2 coefficient at k z_inf = 0.01
TEST(LinearThinSheet, SmallKLimit) {
  for (double a : {0.0, 1.0}) {
    const LayerModel m = model(a);
    const double c = thin_sheet_k2_coefficient(a);
    double previous = 0;
    for (double kz : {0.04, 0.02, 0.01}) {
      const double k = kz / m.z_inf();
      const double ts = tau_s(m, kz, Parity::Even, Flux::Frozen, 200);
      const double ratio = ts * ts / (2 * k - c * k * k);
      const double err = std::abs((2 * k - ts * ts) / (k * k) / c - 1);
      EXPECT_LT(std::abs(ratio - 1), 3 * kz) << a << " " << kz;  // -> 1 at O(k)
      if (previous > 0) {
        EXPECT_NEAR(previous / err, 2.0, 0.5) << a << " " << kz;  // first order
      }
      previous = err;
      if (kz == 0.01) {
        EXPECT_LT(err, kThinSheetTol) << a;
      }
    }
  }
}

// Second order in the z resolution.
TEST(LinearConvergence, SecondOrderInNz) {
  for (double a : {0.0, 1.0}) {
    const LayerModel m = model(a);
    const double s1 = tau_s(m, 0.6, Parity::Even, Flux::Frozen, 50);
    const double s2 = tau_s(m, 0.6, Parity::Even, Flux::Frozen, 100);
    const double s3 = tau_s(m, 0.6, Parity::Even, Flux::Frozen, 200);
    const double order = std::log2((s2 - s1) / (s3 - s2));
    EXPECT_NEAR(order, 2.0, 0.3) << a;
    EXPECT_LT(std::abs(s3 - s2), 1e-4 * s3) << a;
  }
}

// The lid at z_max z_inf: the growth rate does not depend on where it is.
constexpr double kLidTol = 2e-5;  // relative, nz = 100 (the grid changes with z_max too)
TEST(LinearConvergence, LidHeight) {
  for (double a : {0.0, 1.0}) {
    LinearOptions o8 = cells(100), o14 = cells(100);
    o8.z_max = 8, o14.z_max = 14;
    const LayerModel m = model(a);
    const double s8 = growth_rate(m, 0.5 / m.z_inf(), Parity::Even, Flux::Frozen, o8);
    const double s14 = growth_rate(m, 0.5 / m.z_inf(), Parity::Even, Flux::Frozen, o14);
    EXPECT_NEAR(s8 / s14, 1.0, kLidTol) << a;
  }
}

// Frozen flux with B0^2 = alpha0 rho0: Ledoux's mode, scaled to z_inf = 1 + alpha0, is an
// exact s = 0 solution (an incompressible displacement keeps B^2/rho = alpha0, so the total
// pressure (1 + alpha0) rho acts as an isothermal gas's; docs/linear.md): k_marginal z_inf = 1
// for every alpha0. The field stabilises: k_marginal (1/z~) and the largest tau s fall.
constexpr double kFrozenMarginalTol = 1e-3;  // nz = 100: measured 3.9e-4 at alpha0 = 1
TEST(LinearField, FrozenMarginalIsLedouxScaled) {
  for (double a : {0.5, 1.0}) {
    const LayerModel m = model(a);
    const Dispersion d =
        dispersion(m, Parity::Even, Flux::Frozen, 0.9 / m.z_inf(), 1.1 / m.z_inf(), 3, cells(100));
    EXPECT_NEAR(d.k_marginal * m.z_inf(), 1.0, kFrozenMarginalTol) << a;
  }
}

TEST(LinearField, FrozenFluxStabilises) {
  double k_prev = 1e9, s_prev = 1e9;
  for (double a : {0.0, 0.5, 1.0}) {
    const LayerModel m = model(a);
    const Dispersion d =
        dispersion(m, Parity::Even, Flux::Frozen, 0.2 / m.z_inf(), 1.2 / m.z_inf(), 6, cells(40));
    ASSERT_FALSE(std::isnan(d.k_marginal)) << a;
    EXPECT_LT(d.k_marginal, k_prev) << a;
    EXPECT_LT(d.s_fastest * m.tau, s_prev) << a;
    k_prev = d.k_marginal, s_prev = d.s_fastest * m.tau;
  }
}

// With the drift (the paper's eps and tau) the field slips: the growth rate is at least the
// frozen one, and the frozen flux's marginal k grows.
TEST(LinearField, DriftUnstableAtFrozenMarginal) {
  const LayerModel m = LayerModel::from(adl::Params());
  EXPECT_NEAR(m.tau, 0.156021, 1e-5);
  const Dispersion frozen =
      dispersion(m, Parity::Even, Flux::Frozen, 0.6 / m.z_inf(), 1.2 / m.z_inf(), 4, cells(60));
  ASSERT_FALSE(std::isnan(frozen.k_marginal));
  EXPECT_GT(growth_rate(m, frozen.k_marginal, Parity::Even, Flux::Drift, cells(60)), 0.1);
  for (double kz : {0.1, 0.4, 0.8})
    EXPECT_GT(tau_s(m, kz, Parity::Even, Flux::Drift, 60), tau_s(m, kz, Parity::Even, Flux::Frozen, 60));
}

// tau = t_dyn/t_AD sets how far the field slips while the mode grows: from frozen (tau -> 0)
// to a field that slips freely (tau -> inf, here 100 against 1000), tau s grows monotonically.
constexpr double kDecoupledTol = 0.01;  // relative, tau s at tau = 100 against tau = 1000
TEST(LinearField, DriftBetweenFrozenAndDecoupled) {
  for (double kz : {0.5, 0.9, 1.05}) {
    LayerModel m = model(1.0);
    double previous = tau_s(m, kz, Parity::Even, Flux::Frozen, 60);
    for (double tau : {0.156021, 1.0, 10.0, 100.0}) {
      m.tau = tau;
      const double ts = tau_s(m, kz, Parity::Even, Flux::Drift, 60);
      EXPECT_GT(ts, previous) << kz << " " << tau;
      previous = ts;
    }
    m.tau = 1000;
    EXPECT_NEAR(tau_s(m, kz, Parity::Even, Flux::Drift, 60) / previous, 1.0, kDecoupledTol) << kz;
  }
}

// The mode the 2D solver seeds: Re s as growth_rate gives it, drho on the centres, max 1.
TEST(LinearMode, FastestModeOfTheMagnetisedLayer) {
  const LayerModel m = LayerModel::from(adl::Params());
  for (Flux f : {Flux::Frozen, Flux::Drift}) {
    const Mode mode = fastest_mode(m, 0.4 / m.z_inf(), Parity::Even, f, cells(60));
    EXPECT_DOUBLE_EQ(mode.growth_rate, growth_rate(m, 0.4 / m.z_inf(), Parity::Even, f, cells(60)));
    EXPECT_NEAR(mode.frequency, 0.0, 1e-9);  // a real growth rate there
    ASSERT_EQ(mode.z.size(), 60u);
    ASSERT_EQ(mode.drho.size(), 60u);
    double peak = 0;
    for (double d : mode.drho) peak = std::max(peak, std::abs(d));
    EXPECT_NEAR(peak, 1.0, 1e-12);
    EXPECT_GT(mode.drho.front(), 0.5);  // the sausage mode peaks at the mid-plane
    EXPECT_LT(std::abs(mode.drho.back()), 1e-6);
  }
}

TEST(LinearInput, BadInputRefused) {
  const LayerModel m = model(1);
  EXPECT_THROW(growth_rate(m, 0.0, Parity::Even, Flux::Frozen), std::invalid_argument);
  EXPECT_THROW(growth_rate(m, -1.0, Parity::Even, Flux::Frozen), std::invalid_argument);
  EXPECT_THROW(growth_rate(m, std::nan(""), Parity::Even, Flux::Frozen), std::invalid_argument);
  EXPECT_THROW(fastest_mode(m, 0.5, Parity::Even, Flux::Frozen, cells(15)), std::invalid_argument);
  EXPECT_THROW(dispersion(m, Parity::Even, Flux::Frozen, 0.0, 1.0, 5), std::invalid_argument);
  EXPECT_THROW(dispersion(m, Parity::Even, Flux::Frozen, 1.0, 0.5, 5), std::invalid_argument);
  EXPECT_THROW(dispersion(m, Parity::Even, Flux::Frozen, 0.1, 1.0, 2), std::invalid_argument);
  LayerModel bad = m;
  bad.alpha0 = -1;
  EXPECT_THROW(growth_rate(bad, 0.5, Parity::Even, Flux::Frozen), std::invalid_argument);
}

}  // namespace
