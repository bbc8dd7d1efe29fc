// The unstable-step watch (solver/sph/stability.hpp) and the hard cases of the matrix
// (adlayer stability, docs/stability.md) that it once stopped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "solver/core/params.hpp"
#include "solver/sph/particles.hpp"
#include "solver/sph/sph_solver.hpp"
#include "solver/sph/stability.hpp"

namespace {
using namespace adl;

constexpr auto kCloud = std::uint8_t(sph::Flag::Cloud);

// n cloud ions in z order, ids 0..n-1; ion 20's B overshoots back and forth, x2 each step,
// from 1e-3 of B: an unstable drift's signature
std::vector<double> ringing_field(int step, size_t n) {
  std::vector<double> B(n, 1.0);
  B[20] = 1.0 + 1e-3 * std::pow(-2.0, step);
  return B;
}

std::vector<long> ids(size_t n) {
  std::vector<long> id(n);
  for (size_t k = 0; k < n; ++k) id[k] = long(k);
  return id;
}

TEST(OscillationWatch, GrowingOvershootIsUnstable) {
  sph::OscillationWatch watch;
  const std::vector<std::uint8_t> flag(40, kCloud);
  int steps = 0;
  for (; steps < 12 && !watch.unstable(); ++steps) watch.observe(ids(40), ringing_field(steps, 40), flag);
  ASSERT_TRUE(watch.unstable());
  EXPECT_EQ(watch.ion(), 20);
  EXPECT_GE(watch.growth(), sph::OscillationWatch::kGrowth);
  EXPECT_LE(steps, sph::OscillationWatch::kStreak + 3);
}

TEST(OscillationWatch, StepsWithANeighbourEscapingAreNoOvershoot) {
  // The same field series, but the outermost ion, within the watch's reach of ion 20, escapes
  // every other step (a receding edge): those steps change B = Phi n by the neighbour's exit,
  // not by the drift, and must end the streak.
  sph::OscillationWatch watch;
  size_t n = 21 + sph::OscillationWatch::kReach;  // ion 20 and its reach
  for (int step = 0; step < 12; ++step) {
    if (step % 2 == 1) --n;  // the outermost escaped (removed from the arrays)
    watch.observe(ids(n), ringing_field(step, n), std::vector<std::uint8_t>(n, kCloud));
  }
  EXPECT_FALSE(watch.unstable());
  // with the ions held again it is caught
  for (int step = 12; step < 24 && !watch.unstable(); ++step)
    watch.observe(ids(n), ringing_field(step, n), std::vector<std::uint8_t>(n, kCloud));
  EXPECT_TRUE(watch.unstable());
}

TEST(OscillationWatch, IonsFrozenIntoTheEnvelopeStillCount) {
  // sph_edge_ions = freeze: an ion beyond the edge stays in the sums (flag Envelope), so the
  // ions around ion 20 are the same and its ringing is caught
  sph::OscillationWatch watch;
  std::vector<std::uint8_t> flag(40, kCloud);
  size_t next = 39;
  for (int step = 0; step < 12 && !watch.unstable(); ++step) {
    if (step % 2 == 1) flag[next--] = std::uint8_t(sph::Flag::Envelope);
    watch.observe(ids(40), ringing_field(step, 40), flag);
  }
  EXPECT_TRUE(watch.unstable());
}

TEST(SphStability, RecedingEdgeFinishesAndConvergesWithTheStep) {
  // Hard case of the matrix: N = 2000, alpha0 = 1, eps' x 100, C x 0.1 (one ion leaves the
  // edge every other step) stopped at t~ = 0.089 with "unstable step" at cloud ion 2 from
  // the edge; counted apart from escapes it runs to t~ = 1, and its edge agrees with half the
  // step (the escapes' timing is first order in the step: measured 0.21870 against 0.21564
  // for the flux integral, 10.84 against 10.32 for the edge's z~).
  Params p;
  p.set("sph_particles", 2000.0);
  p.set("alpha0", 1.0);
  p.set("ion_c_prime", 100.0 * p.real("ion_c_prime"));
  p.set("ion_c", 0.1 * p.real("ion_c"));
  std::vector<double> flux, central_b, escaped;
  for (double courant : {0.6, 0.3}) {
    p.set("sph_courant", courant);
    sph::SphSolver s(p);
    s.advance_to(1.0);
    const Diagnostics d = s.diagnostics();
    flux.push_back(s.flux_integral());
    central_b.push_back(s.central_field());
    escaped.push_back(d.get("escaped"));
    std::printf("sph_courant = %g: %ld steps, %g ions escaped, flux integral %.6g, B_c %.8g\n",
                courant, d.steps, d.get("escaped"), flux.back(), central_b.back());
  }
  EXPECT_GT(escaped[0], 50.0);  // the edge recedes: the case the watch has to tell apart
  constexpr double kFluxTolerance = 0.03;     // relative, first order in the step at the edge
  constexpr double kCentralTolerance = 1e-4;  // relative: the interior does not see the edge
  EXPECT_NEAR(flux[0], flux[1], kFluxTolerance * flux[1]);
  EXPECT_NEAR(central_b[0], central_b[1], kCentralTolerance * central_b[1]);
}

}  // namespace
