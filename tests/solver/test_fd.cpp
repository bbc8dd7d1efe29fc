// Quasi-static finite-difference solver (paper eqs. 16-19, Fig. 2; Shu 1983):
// exact initial state, second-order convergence, flux conservation and loss,
// the approach to the Spitzer sheet, robustness for other alpha0.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/fd/fd_solver.hpp"
#include "solver/numerics/tridiagonal.hpp"
#include "solver/core/norms.hpp"
#include "solver/physics/layer.hpp"

using namespace adl;

namespace {
FdConfig config(double alpha0, double eps, int points, double dt_max) {
  FdConfig c;
  c.alpha0 = alpha0;
  c.eps = eps;
  c.points = points;
  c.dt_max = dt_max;
  return c;
}
FdConfig paper_config() { return FdConfig::from(Params()); }

Profile run(const FdConfig& c, double t) {
  FdSolver s(c);
  s.advance_to(t);
  return s.profile();
}

// L1 relative difference of field f over |z| <= z_max (4.5 z_inf).
double l1(const Profile& a, const Profile& b, const std::vector<double> Profile::*f, double z_max) {
  NormWindow w;
  w.z_max = z_max;
  return error_norms(a.z, a.*f, b.z, b.*f, w).L1_rel;
}

constexpr double kRoundOff = 1e-13;
}  // namespace

TEST(FdSolver, InitialStateIsEquations20And21) {
  const FdConfig c = paper_config();
  FdSolver s(c);
  const Profile p = s.profile();
  double worst_rho = 0, worst_B = 0, worst_z = 0, worst_vd = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double z = p.z[i];
    // z(sigma) of eq. (20): z~ = (1 + alpha0) artanh(sigma~).
    // (atanh amplifies the rounding of sigma by 1/(1-sigma^2): compare inside the cloud.)
    if (z <= 4.5 * (1 + c.alpha0))
      worst_z = std::max(worst_z, std::abs(z - (1 + c.alpha0) * std::atanh(p.sigma[i])) /
                                      std::max(1.0, z));
    worst_rho = std::max(worst_rho, std::abs(p.rho[i] / layer::initial_rho(z, c.alpha0) - 1));
    worst_B = std::max(worst_B, std::abs(p.B[i] / layer::initial_B(z, c.alpha0) - 1));
    if (z <= 4.5 * (1 + c.alpha0))
      worst_vd = std::max(worst_vd, std::abs(p.vd[i] - layer::initial_vd(z, c.alpha0, c.eps)) /
                                        layer::initial_vd(4.5 * (1 + c.alpha0), c.alpha0, c.eps));
  }
  EXPECT_LT(worst_rho, kRoundOff);
  EXPECT_LT(worst_B, kRoundOff);
  EXPECT_LT(worst_z, 1e-11);
  // v_d is a second-order difference of the (exact) B^2 nodes: discretisation error only.
  EXPECT_LT(worst_vd, 1e-5);
  // Mid-plane: symmetry plane, v_d = 0 and dB/dsigma = 0 (to second order).
  EXPECT_EQ(p.vd[0], 0.0);
  EXPECT_LT(std::abs(p.B[1] - p.B[0]) / p.B[0], 1e-4);
}

TEST(FdSolver, MidPlaneStaysASymmetryPlane) {
  const Profile p = run(paper_config(), 3.0);
  EXPECT_EQ(p.vd[0], 0.0);
  EXPECT_EQ(p.v[0], 0.0);
  // dB/ds ~ O(ds) at the first node: B[1] - B[0] is second order small.
  EXPECT_LT(std::abs(p.B[1] - p.B[0]) / p.B[0], 1e-4);
}

// Successive resolutions N, 2N, 4N with dt ~ 1/N: observed order >= 1.8 (issue 2).
class FdConvergence : public ::testing::TestWithParam<double> {};

TEST_P(FdConvergence, SecondOrderInSpaceAndTime) {
  const double t = GetParam();
  const double z_max = 4.5 * 2.0;
  std::vector<Profile> p;
  const FdConfig def = paper_config();
  for (int n : {2000, 4000, 8000}) p.push_back(run(config(1.0, def.eps, n, def.dt_max * 2000 / n), t));
  const double e1 = l1(p[0], p[1], &Profile::B, z_max);
  const double e2 = l1(p[1], p[2], &Profile::B, z_max);
  const double order = std::log2(e1 / e2);
  std::printf("t~ = %g: successive L1 rel of B %.3e %.3e, order %.2f\n", t, e1, e2, order);
  EXPECT_GE(order, 1.8);
  EXPECT_LE(order, 2.5);  // a larger order would mean the errors are not asymptotic
}
INSTANTIATE_TEST_SUITE_P(Times, FdConvergence, ::testing::Values(1.0, 20.0));

TEST(FdSolver, DefaultResolutionWithin1e4OfConverged) {
  const FdConfig def = paper_config();
  FdConfig fine = def;
  fine.points = 16000;
  fine.dt_max = def.dt_max / 8;
  const double z_max = 4.5 * (1 + def.alpha0);
  FdSolver a(def), b(fine);
  for (double t : {1.0, 20.0}) {
    a.advance_to(t);
    b.advance_to(t);
    const Profile pa = a.profile(), pb = b.profile();
    const double eB = l1(pa, pb, &Profile::B, z_max), er = l1(pa, pb, &Profile::rho, z_max);
    std::printf("t~ = %g: default vs 16000 points: L1 rel B %.2e rho %.2e\n", t, eB, er);
    EXPECT_LT(eB, 1e-4);
    EXPECT_LT(er, 1e-4);
  }
}

TEST(FdSolver, FluxConservedWhenEpsPrimePositive) {
  FdSolver s(paper_config());
  const double m0 = s.flux();
  for (double t : {1.0, 5.0, 20.0}) {
    s.advance_to(t);
    EXPECT_LT(std::abs(s.flux() / m0 - 1.0), 1e-10) << "t~ = " << t;
  }
}

// With eps' = 0 flux leaves through the surface at the initial rate alpha0^{3/2}/(1+alpha0).
class FdFluxLoss : public ::testing::TestWithParam<double> {};

TEST_P(FdFluxLoss, InitialLossRate) {
  const double alpha0 = GetParam();
  const double expected = std::pow(alpha0, 1.5) / (1.0 + alpha0);
  FdConfig c = paper_config();
  c.alpha0 = alpha0;
  c.eps = 0.0;
  c.dt_max = 1e-5;
  FdSolver s(c);
  EXPECT_NEAR(-s.surface_flux() / expected, 1.0, 1e-3);
  const double m0 = s.flux(), dt = 1e-4;
  s.advance_to(dt);
  EXPECT_NEAR((m0 - s.flux()) / dt / expected, 1.0, 1e-3);
}
INSTANTIATE_TEST_SUITE_P(Alpha0, FdFluxLoss, ::testing::Values(0.25, 1.0, 4.0));

TEST(FdSolver, DensityMovesFromInitialTowardSpitzerSheet) {
  // rho~ goes from sech^2(z/2)/2 (alpha0 = 1) toward sech^2(z) as flux drains.
  FdSolver s(paper_config());
  double previous = 1e300;
  for (double t : {0.0, 3.0, 5.0, 10.0, 20.0}) {
    s.advance_to(t);
    const Profile p = s.profile();
    std::vector<double> spitzer(p.size());
    for (size_t i = 0; i < p.size(); ++i) spitzer[i] = layer::spitzer_rho(p.z[i]);
    NormWindow w;
    w.z_max = 9.0;
    const double d = error_norms(p.z, p.rho, p.z, spitzer, w).L1_rel;
    std::printf("t~ = %4g: L1 rel distance of rho to sech^2 z = %.4f, rho_c = %.4f\n", t, d,
                p.rho[0]);
    EXPECT_LT(d, previous) << "t~ = " << t;
    previous = d;
    if (t == 0.0) {
      EXPECT_NEAR(p.rho[0], 0.5, kRoundOff);
    }
  }
  EXPECT_LT(previous, 0.1);  // at t~ = 20 within 10% of the Spitzer sheet
  EXPECT_GT(s.profile().rho[0], 0.95);
}

// Other field strengths: no negative density, no stalled step, flux conserved (eps' > 0) or
// draining monotonically (eps' = 0), central density rising toward 1.
struct Case {
  double alpha0;
  bool eps_zero;
};
class FdRobust : public ::testing::TestWithParam<Case> {};

TEST_P(FdRobust, RunsToTwentyWithPositiveDensity) {
  const Case k = GetParam();
  FdConfig c = paper_config();
  c.alpha0 = k.alpha0;
  Params prm;
  prm.set("alpha0", k.alpha0);
  c.eps = k.eps_zero ? 0.0 : prm.tilde_units().eps_tilde;
  FdSolver s(c);
  const double m0 = s.flux();
  double last_flux = m0, last_rho_c = 0.0;
  for (double t : {0.5, 2.0, 5.0, 10.0, 20.0}) {
    ASSERT_NO_THROW(s.advance_to(t)) << "alpha0 " << k.alpha0;
    EXPECT_EQ(s.time(), t);
    const Profile p = s.profile();
    for (size_t i = 0; i < p.size(); ++i) {
      ASSERT_GT(p.rho[i], 0.0) << "node " << i;
      ASSERT_GE(p.B[i], 0.0) << "node " << i;
    }
    EXPECT_GT(p.rho[0], last_rho_c);
    last_rho_c = p.rho[0];
    if (k.eps_zero) {
      EXPECT_LT(s.flux(), last_flux);
    } else {
      EXPECT_LT(std::abs(s.flux() / m0 - 1), 1e-10);
    }
    last_flux = s.flux();
  }
  EXPECT_LT(s.diagnostics().steps, 2000);
}
INSTANTIATE_TEST_SUITE_P(Alpha0, FdRobust,
                         ::testing::Values(Case{0.25, false}, Case{4.0, false}, Case{0.25, true},
                                           Case{4.0, true}, Case{1.0, true}));

TEST(Tridiagonal, SolvesAKnownSystem) {
  // -x[i-1] + 4 x[i] - x[i+1] = b with x = i^2 known.
  const size_t n = 50;
  std::vector<double> lo(n, -1.0), di(n, 4.0), up(n, -1.0), b(n), work(n);
  lo[0] = 0;
  up[n - 1] = 0;
  auto x = [](size_t i) { return double(i * i); };
  for (size_t i = 0; i < n; ++i)
    b[i] = 4 * x(i) - (i > 0 ? x(i - 1) : 0.0) - (i + 1 < n ? x(i + 1) : 0.0);
  solve_tridiagonal(lo, di, up, b, work);
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(b[i], x(i), 1e-9 * (1 + x(i)));
}
