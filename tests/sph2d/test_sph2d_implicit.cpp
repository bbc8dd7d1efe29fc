// The 2D layer's implicit drift (solver/sph2d/implicit_drift2d.hpp): the same layer as the
// explicit drift, in fewer steps, not limited by the drift's diffusion (docs/layer2d.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "solver/core/params.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace {
using namespace adl;
using sph2d::Sph2dSolver;

// A short box at fine z resolution: the explicit drift is limited by its diffusion there.
Params fine_layer(const std::string& drift_step, double courant) {
  Params p;
  p.set("sph2d_particles", 4096.0);
  p.set("sph2d_box", 2.0);
  p.set("sph2d_relax", 0.5);
  p.set("sph2d_drift_step", drift_step);
  p.set("sph2d_courant", courant);
  return p;
}

constexpr double kRun = 0.1;  // t~, about 2 t_dyn: the field drifts measurably
// Each ion's B after the implicit steps against the explicit ones', inside 2 z_inf: the
// first-order error of the larger implicit steps. Measured at sph2d_courant = 0.3: rms
// 1.25e-3, max 5.1e-3 (at the lattice's seam near z~ = 2.7, where a row's particle count
// halves), against the drift's own change of B, 5.5e-2; at 0.15 both about halve.
constexpr double kRmsTolerance = 2e-3;
constexpr double kMaxOfChange = 0.15;      // the largest difference, of the drift's change
constexpr double kFirstOrderRatio = 0.7;   // halving the step (0.5 for first order)

struct Comparison {
  double diff = 0, change = 0, rms = 0;
  long count = 0;
  long steps_explicit = 0, steps_implicit = 0;
};

Comparison compare(double courant) {
  Sph2dSolver ex(fine_layer("explicit", courant)), im(fine_layer("implicit", courant));
  const std::vector<double> b0 = ex.ions().B;
  const double flux0 = im.flux_carried();
  ex.advance_to(kRun);
  im.advance_to(kRun);
  Comparison c;
  EXPECT_EQ(ex.ions_escaped(), 0);
  EXPECT_EQ(im.ions_escaped(), 0);
  if (ex.ions().size() != b0.size() || im.ions().size() != b0.size()) return c;
  for (size_t a = 0; a < b0.size(); ++a) {  // ion by ion (the same ids: none escaped)
    if (std::abs(ex.ions().z[a]) > 2.0 * ex.config().z_inf) continue;
    const double d = std::abs(ex.ions().B[a] - im.ions().B[a]);
    c.rms += d * d;
    ++c.count;
    c.diff = std::max(c.diff, d);
    c.change = std::max(c.change, std::abs(ex.ions().B[a] - b0[a]));
  }
  c.rms = std::sqrt(c.rms / double(std::max(1L, c.count)));
  c.steps_explicit = ex.steps();
  c.steps_implicit = im.steps();
  std::printf("courant %.2f: explicit %ld steps (%s), implicit %ld steps (%s, %.1f CG "
              "iterations a step); |B_ex - B_im| max %.3g rms %.3g, the drift's change of B %.3g\n",
              courant, ex.steps(), ex.diagnostics().limiter.c_str(), im.steps(),
              im.diagnostics().limiter.c_str(), double(im.drift_iterations()) / im.steps(),
              c.diff, c.rms, c.change);
  EXPECT_EQ(ex.diagnostics().limiter, "drift diffusion");
  EXPECT_NE(im.diagnostics().limiter, "drift diffusion");
  EXPECT_NEAR((im.flux_carried() + im.flux_escaped()) / flux0, 1.0, 1e-12);
  return c;
}

TEST(ImplicitDrift, AgreesWithTheExplicitDriftInFewerStepsToFirstOrder) {
  const Comparison coarse = compare(0.3), fine = compare(0.15);
  EXPECT_LT(2 * coarse.steps_implicit, coarse.steps_explicit);
  EXPECT_GT(coarse.change, 10 * kRmsTolerance) << "the run is too short to test the drift";
  EXPECT_LT(coarse.rms, kRmsTolerance);
  EXPECT_LT(coarse.diff, kMaxOfChange * coarse.change);
  EXPECT_LT(fine.rms, kFirstOrderRatio * coarse.rms);
  EXPECT_LT(fine.diff, kFirstOrderRatio * coarse.diff);
}

}  // namespace
