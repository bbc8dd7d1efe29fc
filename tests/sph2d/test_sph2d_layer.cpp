// The 2D two-fluid SPH layer: conservation, symmetry, restarts, threads and bad input
// (docs/layer2d.md "Validation").
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "solver/core/params.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace {
using namespace adl;
using sph2d::Sph2dSolver;

Params layer_params(long particles, double alpha0, bool drift) {
  Params p;
  p.set("sph2d_particles", double(particles));
  p.set("alpha0", alpha0);
  p.set("sph_drift", drift ? 1.0 : 0.0);
  return p;
}

double total_speed_momentum(const Sph2dSolver& s) {
  double p = 0;
  for (size_t a = 0; a < s.neutrals().size(); ++a)
    p += s.neutrals().m[a] * std::hypot(s.neutrals().vx[a], s.neutrals().vz[a]);
  return p;
}

// Mass is exact, the flux carried plus the flux that left with bared ions is the initial
// flux to round-off, and momentum stays at round-off relative to sum m |v| (pairwise forces,
// the drag handed on in full, the mesh gravity's antisymmetric gradient).
TEST(Sph2dLayer, ConservesMassFluxAndMomentum) {
  Params p = layer_params(4096, 1.0, true);
  p.set("sph2d_perturbation", "noise");
  p.set("sph2d_amplitude", 0.01);
  Sph2dSolver s(p);
  const double mass0 = s.neutral_mass(), flux0 = s.flux_carried();
  s.advance_to(0.6);
  EXPECT_GT(s.ions_escaped(), 0) << "the run should bare some ions at the surface";
  EXPECT_EQ(s.neutral_mass(), mass0);
  EXPECT_NEAR((s.flux_carried() + s.flux_escaped()) / flux0, 1.0, 1e-12);
  const double scale = total_speed_momentum(s);
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(std::abs(s.momentum_x()) / scale, 1e-12);
  EXPECT_LT(std::abs(s.momentum_z()) / scale, 1e-12);
}

// With no perturbation the layer stays uniform in x: the lowest modes' amplitudes stay at
// round-off (the growth of the unstable ones from 1e-16 included).
TEST(Sph2dLayer, UnperturbedLayerStaysUniformInX) {
  Sph2dSolver s(layer_params(4096, 1.0, true));
  s.advance_to(0.5);
  for (int n = 1; n <= 4; ++n) {
    EXPECT_LT(s.mode_amplitude(n, sph2d::Parity::Even), 1e-12) << "mode " << n;
    EXPECT_LT(s.mode_amplitude(n, sph2d::Parity::Odd), 1e-12) << "mode " << n;
  }
}

// A restored snapshot continues bit for bit; two threads give the same bits as one.
TEST(Sph2dLayer, RestartAndThreadsAreBitIdentical) {
  Params p = layer_params(2048, 1.0, true);
  p.set("sph2d_perturbation", "noise");
  p.set("sph2d_amplitude", 0.01);
  Sph2dSolver a(p);
  a.advance_to(0.1);
  const SolverState mid = a.snapshot();
  a.advance_to(0.2);
  Sph2dSolver b(p);
  b.restore(mid);
  b.advance_to(0.2);
  p.set("sph_threads", 2.0);
  Sph2dSolver c(p);
  c.advance_to(0.1);  // the same stops: advance_to ends a step on each
  c.advance_to(0.2);
  ASSERT_EQ(a.neutrals().size(), b.neutrals().size());
  ASSERT_EQ(a.ions().size(), b.ions().size());
  ASSERT_EQ(a.ions().size(), c.ions().size());
  for (size_t k = 0; k < a.neutrals().size(); ++k) {
    EXPECT_EQ(a.neutrals().x[k], b.neutrals().x[k]);
    EXPECT_EQ(a.neutrals().vz[k], b.neutrals().vz[k]);
    EXPECT_EQ(a.neutrals().x[k], c.neutrals().x[k]);
    EXPECT_EQ(a.neutrals().vz[k], c.neutrals().vz[k]);
  }
  for (size_t k = 0; k < a.ions().size(); ++k) {
    EXPECT_EQ(a.ions().z[k], b.ions().z[k]);
    EXPECT_EQ(a.ions().z[k], c.ions().z[k]);
  }
  EXPECT_EQ(a.steps(), b.steps());
}

TEST(Sph2dLayer, RefusesABadSnapshotAndAnOtherSolversOne) {
  Sph2dSolver s(layer_params(2048, 1.0, true));
  SolverState st = s.snapshot();
  st.solver = "sph";
  EXPECT_THROW(s.restore(st), std::runtime_error);
  st = s.snapshot();
  for (auto& [name, v] : st.arrays)
    if (name == "nb_index") v[0] = 1e9;  // a neighbour past the neutrals
  try {
    s.restore(st);
    FAIL() << "a neighbour index past the neutrals was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nb_index"), std::string::npos) << e.what();
  }
}

// A box too short for the layer's smoothing lengths is refused naming what to change.
TEST(Sph2dLayer, RefusesABoxShorterThanTheKernels) {
  Params p = layer_params(512, 1.0, true);
  p.set("sph2d_box", 0.5);
  try {
    Sph2dSolver s(p);
    FAIL() << "a box of 0.5 z_inf with 256 neutrals was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sph2d_box"), std::string::npos) << e.what();
  }
}

}  // namespace
