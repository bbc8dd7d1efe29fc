// The dynamic grid solver (solver/grid): held equilibrium, energy, quasi-static limit,
// convergence. Numbers quoted in the comments are measured (docs/grid.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/fd/fd_solver.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/core/norms.hpp"
#include "solver/core/params.hpp"
#include "solver/physics/layer.hpp"

using namespace adl;

namespace {
const Params kPaper;
constexpr double kWindow = 9.0;  // |z~| <= 4.5 z_inf for alpha0 = 1

GridConfig paper(GridEdge edge, int points, double dt_max) {
  GridConfig c = GridConfig::from(kPaper);
  c.edge = edge;
  c.points = points;
  c.dt_max = dt_max;
  return c;
}

double b_difference(const Profile& a, const Profile& ref) {
  return error_norms(a.z, a.B, ref.z, ref.B, NormWindow{kWindow, Parity::Symmetric}).L1_rel;
}

Profile run(const GridConfig& c, double t) {
  GridSolver g(c);
  g.advance_to(t);
  return g.profile();
}
}  // namespace

TEST(GridConfig, PaperTimeRatioAndDefaults) {
  const GridConfig c = GridConfig::from(kPaper);
  EXPECT_NEAR(c.time_ratio, 0.156, 0.002);  // physics.md: about 0.16
  EXPECT_EQ(c.points, 2000);
  EXPECT_EQ(c.edge, GridEdge::Surface);
  EXPECT_TRUE(c.drift);
  Params p;
  p.set("grid_time_ratio_scale", 0.25);
  p.set("grid_edge", "truncated");
  const GridConfig q = GridConfig::from(p);
  EXPECT_NEAR(q.time_ratio, 0.25 * c.time_ratio, 1e-15);
  EXPECT_EQ(q.edge, GridEdge::Truncated);
  EXPECT_THROW(p.set("grid_edge", "open"), ParamError);
}

TEST(GridSolver, InitialStateIsTheProfileOfEqs20And21ToSecondOrder) {
  // The discrete equilibrium (rho_i = q_i / (1 + alpha0) at the nodes, heights summed from
  // dz = vol / rho) differs from z = 2 artanh(s) at second order in the spacing.
  for (GridEdge edge : {GridEdge::Surface, GridEdge::Truncated}) {
    double previous = 0.0;
    for (int points : {400, 800}) {
      GridSolver g(paper(edge, points, 0.01));
      const Profile p = g.profile();
      double worst = 0;
      for (size_t i = 0; i < p.size() && p.z[i] <= kWindow; ++i) {
        worst = std::max(worst, std::abs(p.rho[i] / layer::initial_rho(p.z[i], 1.0) - 1));
        worst = std::max(worst, std::abs(p.B[i] / layer::initial_B(p.z[i], 1.0) - 1));
        EXPECT_NEAR(p.sigma[i], layer::initial_sigma(p.z[i], 1.0), 2e-3);
      }
      EXPECT_LT(worst, 2e-3);  // measured 1.8e-3 (surface), 6.3e-4 (truncated) at 400 nodes
      if (previous > 0) {
        EXPECT_GT(previous / worst, 3.5);
      }
      previous = worst;
    }
  }
}

TEST(GridSolver, DriftOffHoldsTheInitialStateToRoundOff) {
  for (GridEdge edge : {GridEdge::Surface, GridEdge::Truncated}) {
    GridConfig c = paper(edge, 1000, 0.01);
    c.drift = false;
    GridSolver g(c);
    const Profile p0 = g.profile();
    const double flux0 = g.flux(), energy0 = g.energy();
    g.advance_to(3.0);
    const Profile p = g.profile();
    EXPECT_LT(g.max_displacement(), 1e-7) << "edge " << int(edge);
    EXPECT_LT(g.diagnostics().get("v_max"), 1e-6);
    EXPECT_NEAR(g.flux() / flux0, 1.0, 1e-12);  // BDF2 weights sum to 0 up to rounding
    EXPECT_NEAR(g.energy(), energy0, 1e-12);
    double worst = 0;
    for (size_t i = 0; i < p.size(); ++i) worst = std::max(worst, std::abs(p.B[i] / p0.B[i] - 1));
    EXPECT_LT(worst, 1e-8);
    EXPECT_NEAR(p.rho[0] / p0.rho[0], 1.0, 1e-10);  // Newton tolerance 1e-11 per step
  }
}

TEST(GridSolver, EnergyIsConservedWithoutDriftAndViscosity) {
  // A breathing kick v = 0.02 s (dynamical units); the semi-discrete energy is exact, so
  // what changes is the BDF2 error, which falls faster than dt (measured 3.1e-4 -> 4.9e-5
  // of the kinetic energy at t~ = 1 from dt = 0.005 to 0.0025).
  for (GridEdge edge : {GridEdge::Truncated, GridEdge::Surface}) {
    std::vector<double> drift;
    for (double dt : {0.005, 0.0025}) {
      GridConfig c = paper(edge, 400, dt);
      c.drift = false;
      c.viscosity = 0.0;
      c.initial_kick = 0.02;
      GridSolver g(c);
      const double E0 = g.energy(), K0 = g.kinetic_energy();
      ASSERT_GT(K0, 1e-5);
      g.advance_to(1.0);
      EXPECT_GT(g.kinetic_energy(), 1e-3 * K0);  // it still moves
      drift.push_back(std::abs(g.energy() - E0) / K0);
    }
    EXPECT_LT(drift[0], 1e-3);
    EXPECT_GT(drift[0] / drift[1], 3.0);
  }
}

TEST(GridSolver, EnergyDecreasesWithViscosityOrDrift) {
  // Linear viscosity on a kicked layer, the ambipolar drift with the default (quadratic)
  // viscosity, and the drift alone (truncated edge): E never rises.
  GridConfig viscous = paper(GridEdge::Truncated, 400, 0.005);
  viscous.drift = false;
  viscous.viscosity = 0.0;
  viscous.viscosity_linear = 0.5;
  viscous.initial_kick = 0.02;
  GridConfig drifting = paper(GridEdge::Surface, 400, 0.01);
  GridConfig drift_only = paper(GridEdge::Truncated, 400, 0.01);  // no shock, no viscosity
  drift_only.viscosity = 0.0;
  for (const GridConfig& c : {viscous, drifting, drift_only}) {
    GridSolver g(c);
    const double K0 = std::max(g.kinetic_energy(), 1e-6);
    double previous = g.energy();
    const double E0 = previous;
    for (double t = 0.1; t <= 1.0 + 1e-9; t += 0.1) {
      g.advance_to(t);
      EXPECT_LE(g.energy(), previous + 1e-12) << "t~ = " << t;
      previous = g.energy();
    }
    EXPECT_LT(previous, E0 - 1e-2 * K0);  // decreases by far more than the BDF2 error
  }
}

TEST(GridSolver, MagneticFluxConservedWhenTheEnvelopeIsFrozen) {
  // eps~ > 0: the coefficient of eq. (16) vanishes like rho^2 at the surface.
  GridSolver g(paper(GridEdge::Surface, 400, 0.01));
  const double flux0 = g.flux();
  g.advance_to(1.0);
  EXPECT_NEAR(g.flux() / flux0, 1.0, 1e-10);
  EXPECT_LT(g.diagnostics().get("B_c"), 0.99 * std::sqrt(0.5));  // yet the centre lost flux
}

TEST(GridSolver, ApproachesTheQuasiStaticSolutionAsTheTimeRatioFalls) {
  // Dynamic minus quasi-static B(z), L1 rel, |z| <= 9, t~ = 1 (measured 1.05e-2, 2.8e-3,
  // 1.55e-3 for ratio scales 1, 1/2, 1/4 at 1000 nodes).
  const int points = 1000;
  FdConfig f = FdConfig::from(kPaper);
  f.points = points;
  FdSolver fd(f);
  fd.advance_to(1.0);
  const Profile quasi_static = fd.profile();
  std::vector<double> diff;
  for (double scale : {1.0, 0.5, 0.25}) {
    GridConfig c = paper(GridEdge::Surface, points, 0.005);
    c.time_ratio *= scale;
    diff.push_back(b_difference(run(c, 1.0), quasi_static));
    std::printf("time ratio scale %g: dynamic - quasi-static B(z) L1_rel %.3e\n", scale, diff.back());
  }
  EXPECT_LT(diff[0], 2e-2);
  EXPECT_GT(diff[0], 1e-3);  // the dynamic layer is not exactly quasi-static
  EXPECT_LT(diff[1], 0.7 * diff[0]);
  EXPECT_LT(diff[2], 0.7 * diff[1]);
}

namespace {
// B(z) at t~ = 1 on a ladder of resolutions, space and time refined together.
void check_convergence(GridEdge edge, const std::vector<int>& points, double dt_of_2000) {
  std::vector<Profile> p;
  for (int n : points) p.push_back(run(paper(edge, n, dt_of_2000 * 2000.0 / n), 1.0));
  std::vector<double> successive;
  for (size_t k = 0; k + 1 < p.size(); ++k) {
    successive.push_back(b_difference(p[k], p[k + 1]));
    std::printf("edge %d: B(z) L1_rel between %d and %d nodes: %.3e\n", int(edge), points[k],
                points[k + 1], successive.back());
  }
  for (size_t k = 0; k + 1 < successive.size(); ++k) {
    const double order = std::log2(successive[k] / successive[k + 1]);
    EXPECT_GE(order, 1.8) << "edge " << int(edge) << " between " << points[k] << ", "
                          << points[k + 1] << ", " << points[k + 2];
  }
  // The default resolution (2000 nodes, default dt) against the finest run.
  const GridConfig defaults = GridConfig::from(kPaper);
  ASSERT_EQ(defaults.points, 2000);
  ASSERT_EQ(defaults.dt_max, dt_of_2000);
  for (size_t k = 0; k < points.size(); ++k)
    if (points[k] == 2000) {
      const double e = b_difference(p[k], p.back());
      std::printf("edge %d: default (2000 nodes) against the finest (%d): %.3e\n", int(edge),
                  points.back(), e);
      EXPECT_LT(e, 1e-4);
    }
}
}  // namespace

TEST(GridSolver, ConvergesAtSecondOrderTruncatedEdge) {
  check_convergence(GridEdge::Truncated, {500, 1000, 2000, 4000, 8000}, 0.005);
}

TEST(GridSolver, ConvergesAtSecondOrderSurfaceEdge) {
  // 1000 nodes is not yet asymptotic here (order 1.83 from 1000-2000-4000; 1.95 from
  // 2000-4000-8000), probably because the steps of the envelope-shock phase (t~ 0.1-0.3)
  // are set by Newton convergence rather than by grid_dt_max.
  check_convergence(GridEdge::Surface, {2000, 4000, 8000}, 0.005);
}

TEST(GridSolver, ArtificialViscosityConvergesAway) {
  // Effect of the viscosity on B(z) at t~ = 1, |z| <= 9, as the grid is refined (measured:
  // quadratic c = 1 vs 0, truncated: 1.1e-6, 2.8e-7, 7.1e-8; linear c = 0.5 vs 0: 2.5e-4,
  // 1.3e-4, 6.3e-5; surface, where a shock runs out through the envelope and some viscosity
  // is needed, c = 1 vs 2: 3.1e-6 at 250 nodes, 2.3e-7 at 1000).
  auto effect = [](GridEdge edge, int n, bool linear, double c_a, double c_b) {
    Profile p[2];
    for (int k = 0; k < 2; ++k) {
      GridConfig c = paper(edge, n, 0.005);
      (linear ? c.viscosity_linear : c.viscosity) = k ? c_b : c_a;
      p[k] = run(c, 1.0);
    }
    return b_difference(p[0], p[1]);
  };
  std::vector<double> quadratic, linear;
  for (int n : {250, 500, 1000}) {
    quadratic.push_back(effect(GridEdge::Truncated, n, false, 1.0, 0.0));
    linear.push_back(effect(GridEdge::Truncated, n, true, 0.0, 0.5));
    std::printf("%d nodes: viscosity effect quadratic %.3e, linear %.3e\n", n, quadratic.back(),
                linear.back());
  }
  EXPECT_LT(quadratic[0], 1e-5);
  for (size_t k = 0; k + 1 < quadratic.size(); ++k) {
    EXPECT_GE(std::log2(quadratic[k] / quadratic[k + 1]), 1.8);
    EXPECT_GE(std::log2(linear[k] / linear[k + 1]), 0.9);
  }
  const double coarse = effect(GridEdge::Surface, 250, false, 1.0, 2.0);
  const double fine = effect(GridEdge::Surface, 1000, false, 1.0, 2.0);
  std::printf("surface, quadratic 1 vs 2: %.3e (250 nodes), %.3e (1000)\n", coarse, fine);
  EXPECT_LT(fine, 1e-6);
  EXPECT_LT(fine, 0.25 * coarse);
}

TEST(GridSolver, RejectsBadConfiguration) {
  GridConfig c = paper(GridEdge::Surface, 3, 0.01);
  EXPECT_THROW(GridSolver{c}, std::invalid_argument);
  c.points = 100;
  c.time_ratio = 0.0;
  EXPECT_THROW(GridSolver{c}, std::invalid_argument);
}

TEST(GridSolver, SnapshotRestoresBitForBit) {
  GridConfig c = paper(GridEdge::Truncated, 300, 0.01);
  GridSolver a(c);
  a.advance_to(0.3);
  const SolverState st = a.snapshot();
  GridSolver b(c);
  b.restore(st);
  a.advance_to(0.6);
  b.advance_to(0.6);
  const Profile pa = a.profile(), pb = b.profile();
  for (size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.z[i], pb.z[i]);
    ASSERT_EQ(pa.B[i], pb.B[i]);
    ASSERT_EQ(pa.v[i], pb.v[i]);
  }
  GridSolver other(paper(GridEdge::Surface, 300, 0.01));
  EXPECT_THROW(other.restore(st), std::runtime_error);
  GridSolver fewer(paper(GridEdge::Truncated, 200, 0.01));
  EXPECT_THROW(fewer.restore(st), std::runtime_error);
}

TEST(GridSolver, DriftSwitchedOffMidRunFreezesTheFlux) {
  Params p;
  GridConfig c = GridConfig::from(p);
  c.points = 300;
  c.edge = GridEdge::Truncated;
  GridSolver g(c);
  g.advance_to(0.2);
  p.set("grid_drift", "false");
  g.update_parameters(p, {"grid_drift"});
  const double flux = g.flux();
  g.advance_to(0.5);
  EXPECT_NEAR(g.flux() / flux, 1.0, 1e-12);
  EXPECT_THROW(g.update_parameters(p, {"grid_points"}), std::logic_error);  // on restart only
}

TEST(GridSolver, FailsClearlyInsteadOfCrawling) {
  // Without viscosity the envelope shock of the surface edge stops Newton (t~ ~ 0.17).
  GridConfig c = paper(GridEdge::Surface, 300, 0.01);
  c.viscosity = 0.0;
  GridSolver g(c);
  try {
    g.advance_to(1.0);
    ADD_FAILURE() << "expected the run to stop";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("grid_viscosity"), std::string::npos) << e.what();
    EXPECT_LT(g.time(), 0.5);
  }
}
