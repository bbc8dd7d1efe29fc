// The dynamic grid's closed edge (grid_edge = closed): a free surface at the cut held by the
// envelope's weight, no flux through it. Numbers in the comments are measured (docs/grid.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/core/norms.hpp"
#include "solver/core/params.hpp"
#include "solver/grid/grid_solver.hpp"

using namespace adl;

namespace {
const Params kPaper;
constexpr double kRoundOff = 1e-12;    // relative flux change of the closed edge
constexpr double kSphWindow = 6.0;     // |z~| <= 3 z_inf, the SPH comparison window
// observed order (measured 1.78, 1.69: the expanding outer layers are resolved more coarsely
// as they stretch, so not quite the truncated edge's 1.97)
constexpr double kMinOrder = 1.6;

GridConfig paper(GridEdge edge, int points, double dt_max) {
  GridConfig c = GridConfig::from(kPaper);
  c.edge = edge;
  c.points = points;
  c.dt_max = dt_max;
  return c;
}

double b_difference(const Profile& a, const Profile& ref, double window) {
  return error_norms(a.z, a.B, ref.z, ref.B, NormWindow{window, Parity::Symmetric}).L1_rel;
}
}  // namespace

TEST(GridClosedEdge, ParameterChoosesIt) {
  Params p;
  p.set("grid_edge", "closed");
  EXPECT_EQ(GridConfig::from(p).edge, GridEdge::Closed);
}

TEST(GridClosedEdge, KeepsItsFluxAndTheEnvelopeExpands) {
  // Closed: the flux stays to round-off (2.189988 at t~ = 1) and the outer layers, where the
  // flux piles up, expand (z_edge 9.0 -> 25 at 2000 nodes); the truncated edge on the same
  // grid lets flux go (2.19 -> 1.68) and its edge falls in (-> 7.8).
  for (GridEdge edge : {GridEdge::Closed, GridEdge::Truncated}) {
    GridSolver g(paper(edge, 500, 0.01));
    const double flux0 = g.flux(), z0 = g.diagnostics().get("z_edge");
    g.advance_to(1.0);
    const double flux = g.flux(), z1 = g.diagnostics().get("z_edge");
    std::printf("edge %d: flux %.12g -> %.12g, z_edge %.4f -> %.4f\n", int(edge), flux0, flux,
                z0, z1);
    if (edge == GridEdge::Closed) {
      EXPECT_NEAR(flux / flux0, 1.0, kRoundOff);
      EXPECT_GT(z1, 2.0 * z0);
    } else {
      EXPECT_LT(flux / flux0, 0.9);
      EXPECT_LT(z1, z0);
    }
  }
}

TEST(GridClosedEdge, HoldsTheInitialStateWithTheDriftOff) {
  // Eqs. (20)-(21) are an exact discrete equilibrium with the envelope's weight at the edge.
  GridConfig c = paper(GridEdge::Closed, 300, 0.01);
  c.drift = false;
  GridSolver g(c);
  g.advance_to(1.0);
  EXPECT_LT(g.max_displacement(), 1e-9);
}

TEST(GridClosedEdge, ConvergesAtSecondOrder) {
  // B(z) at t~ = 1 over the SPH's window |z~| <= 6, space and time refined together:
  // successive differences 1.88e-4, 5.49e-5, 1.70e-5 (500-1000 ... 2000-4000 nodes).
  const std::vector<int> points = {500, 1000, 2000, 4000};
  std::vector<Profile> p;
  for (int n : points) {
    GridSolver g(paper(GridEdge::Closed, n, 0.005 * 2000.0 / n));
    g.advance_to(1.0);
    p.push_back(g.profile());
  }
  std::vector<double> successive;
  for (size_t k = 0; k + 1 < p.size(); ++k) {
    successive.push_back(b_difference(p[k], p[k + 1], kSphWindow));
    std::printf("closed: B(z) L1_rel between %d and %d nodes: %.3e\n", points[k], points[k + 1],
                successive.back());
  }
  for (size_t k = 0; k + 1 < successive.size(); ++k)
    EXPECT_GE(std::log2(successive[k] / successive[k + 1]), kMinOrder);
  const double e = b_difference(p[2], p[3], kSphWindow);  // the default 2000 against 4000
  EXPECT_LT(e, 1e-4);
}

TEST(GridClosedEdge, SnapshotRestoresBitForBitAndRefusesTheOtherEdge) {
  GridConfig c = paper(GridEdge::Closed, 300, 0.01);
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
  }
  GridSolver truncated(paper(GridEdge::Truncated, 300, 0.01));
  EXPECT_THROW(truncated.restore(st), std::runtime_error);
  EXPECT_THROW(b.restore(truncated.snapshot()), std::runtime_error);
}
