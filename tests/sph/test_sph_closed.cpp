// The SPH's closed edge (sph_boundary_field = closed): no ion and no flux leaves the cloud,
// the envelope holds it with its weight and the outer layers expand; against the grid's
// closed edge (grid_edge = closed). Measured numbers in docs/validation.md and docs/sph.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "solver/core/norms.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/io/snapshot_h5.hpp"
#include "solver/sph/sph_solver.hpp"

using namespace adl;

namespace {
constexpr double kFluxRoundOff = 1e-13;  // relative: sum of the ions' fixed Phi, re-sorted
constexpr double kWindow = 6.0;          // |z~| <= 3 z_inf (alpha0 = 1), as docs/validation.md
constexpr double kPaperTime = 1.0504;    // 5.65e4 yr

Params closed(long n) {
  Params p;
  p.set("sph_particles", double(n));
  p.set("sph_boundary_field", std::string("closed"));
  return p;
}

Profile grid_reference(const std::string& edge, double t) {
  Params q;
  q.set("grid_edge", edge);
  q.set("grid_points", 1000.0);
  GridSolver g(GridConfig::from(q));
  g.advance_to(t);
  return g.profile();
}

double b_error(const sph::SphSolver& s, const Profile& ref) {
  const Profile q = s.profile();
  return error_norms(q.z, q.B, ref.z, ref.B, {kWindow, Parity::Symmetric}).L1_rel;
}

// z of the outermost cloud neutral above the mid-plane
double cloud_edge(const sph::SphSolver& s) {
  double z = 0.0;
  const sph::Neutrals& n = s.neutrals();
  for (size_t k = 0; k < n.size(); ++k)
    if (sph::is_cloud(n.flag[k])) z = std::max(z, n.z[k]);
  return z;
}
}  // namespace

TEST(SphClosedEdge, KeepsEveryIonItsFluxAndTheMassWhileTheEnvelopeExpands) {
  // N = 500 to t~ = 0.5: no ion leaves or is bared, the flux carried is the initial flux to
  // round-off, the neutral mass is exact, and the cloud's edge moves out (20.7 -> 30.8 code
  // units; the grid's closed edge 9.0 -> 16 z~ by t~ = 0.4); the leaking edge on the same run
  // loses ions and flux (24 ions, 10 %) and its edge falls in (22.26 -> 22.19).
  for (const bool is_closed : {true, false}) {
    Params p = closed(500);
    if (!is_closed) p.set("sph_boundary_field", std::string("envelope"));
    sph::SphSolver s(p);
    const double flux0 = s.flux_carried(), mass0 = s.neutral_mass(), z0 = cloud_edge(s);
    s.advance_to(0.5);
    std::printf("%s: flux carried %.15g -> %.15g, escaped %ld, reflected %ld, cloud edge z "
                "%.3f -> %.3f (code units)\n", is_closed ? "closed" : "envelope", flux0,
                s.flux_carried(), s.escaped(), s.reflected(), z0, cloud_edge(s));
    if (is_closed) {
      EXPECT_NEAR(s.flux_carried() / flux0, 1.0, kFluxRoundOff);
      EXPECT_EQ(s.escaped(), 0);
      EXPECT_TRUE(s.bared_events().empty());
      EXPECT_EQ(s.neutral_mass(), mass0);
      EXPECT_GT(cloud_edge(s), 1.2 * z0);
    } else {
      EXPECT_LT(s.flux_carried() / flux0, 0.95);
      EXPECT_LT(cloud_edge(s), z0);
    }
  }
}

TEST(SphClosedEdge, AgreesWithTheClosedGridAndConvergesWithN) {
  // The paper's run to 5.65e4 yr, B(z) L1_rel over |z~| <= 6 against the grid's closed edge
  // (1000 nodes: 5.5e-5 from the converged one): 4.4e-2 (N = 250), 1.8e-2 (N = 500); against
  // the truncated (leaking) grid 4.7e-2, 2.1e-2: the closed SPH converges to the closed grid.
  constexpr double kTol500 = 2.5e-2;  // measured 1.79e-2
  constexpr double kMinFall = 1.8;    // error ratio 250 -> 500 (measured 2.5)
  const Profile closed_grid = grid_reference("closed", kPaperTime);
  const Profile leaking_grid = grid_reference("truncated", kPaperTime);
  double errors[2], leaking[2];
  int k = 0;
  for (long n : {250L, 500L}) {
    sph::SphSolver s(closed(n));
    s.advance_to(kPaperTime);
    errors[k] = b_error(s, closed_grid);
    leaking[k] = b_error(s, leaking_grid);
    std::printf("N = %ld: B L1_rel vs closed grid %.3e, vs truncated grid %.3e (%ld steps)\n", n,
                errors[k], leaking[k], s.steps());
    EXPECT_LT(errors[k], leaking[k]) << n;
    ++k;
  }
  EXPECT_LT(errors[1], kTol500);
  EXPECT_GT(errors[0] / errors[1], kMinFall);
}

TEST(SphClosedEdge, RestartThroughHdf5IsBitIdenticalAndCarriesTheChoice) {
  const Params p = closed(200);
  sph::SphSolver straight(p), first(p);
  straight.advance_to(0.04);  // the same output time cuts the same step
  straight.advance_to(0.1);
  first.advance_to(0.04);
  const std::string path =
      (std::filesystem::temp_directory_path() / "adlayer_sph_closed_snap.h5").string();
  io::write_snapshot(path, {first.snapshot(), p, "", "test", {}});
  const io::Snapshot back = io::read_snapshot(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.params.choice("sph_boundary_field"), "closed");
  sph::SphSolver resumed(back.params);
  resumed.restore(back.state);
  resumed.advance_to(0.1);
  EXPECT_EQ(straight.ions().z, resumed.ions().z);
  EXPECT_EQ(straight.ions().B, resumed.ions().B);
  EXPECT_EQ(straight.neutrals().z, resumed.neutrals().z);
  EXPECT_EQ(straight.neutrals().v, resumed.neutrals().v);
  EXPECT_EQ(straight.steps(), resumed.steps());
  // a snapshot of the other edge is refused, both ways
  Params leaking = p;
  leaking.set("sph_boundary_field", std::string("envelope"));
  sph::SphSolver other(leaking);
  try {
    other.restore(first.snapshot());
    FAIL() << "a closed edge's snapshot was restored into an open edge";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("boundary_field"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resumed.restore(other.snapshot()), std::runtime_error);
}

TEST(SphClosedEdge, EnergyEquationIsRefusedWithTheReason) {
  Params p = closed(200);
  p.set("energy_equation", 1.0);
  try {
    sph::SphSolver s(p);
    FAIL() << "the closed edge with the energy equation was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("isothermal only"), std::string::npos) << e.what();
  }
}
