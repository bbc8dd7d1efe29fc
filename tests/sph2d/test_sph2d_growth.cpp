// The 2D layer's single-mode growth against the linear theory of adlayer linear
// (solver/linear): alpha0 = 0, alpha0 = 1 with the flux frozen, alpha0 = 1 with ambipolar
// diffusion, at three wavelengths each; a stable wavelength stays stable (docs/layer2d.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "solver/core/params.hpp"
#include "solver/linear/linear_layer.hpp"
#include "solver/sph2d/growth_fit.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace {
using namespace adl;

constexpr double kGrowthTolerance = 0.05;  // the 5 %
constexpr double kEfolds = 3.0;            // the run: 3 e-foldings of the linear rate

struct Case {
  double alpha0;
  bool drift;
  double k_zinf;  // k z_inf of the box's first mode
  long particles;
};

Params case_params(const Case& c) {
  Params p;
  p.set("alpha0", c.alpha0);
  p.set("sph_drift", c.drift ? 1.0 : 0.0);
  p.set("sph2d_particles", double(c.particles));
  p.set("sph2d_box", 2.0 * 3.14159265358979323846 / c.k_zinf);
  p.set("sph2d_perturbation", "mode");
  p.set("sph2d_amplitude", 1e-3);
  return p;
}

linear::Flux flux_of(const Case& c) {
  return c.drift && c.alpha0 > 0 ? linear::Flux::Drift : linear::Flux::Frozen;
}

// The mode's amplitude at 40 times over the run; s from A = a cosh(s t) (a start at rest).
sph2d::GrowthFit measure(const Case& c, double t_end, double s_max, double* a_max_ratio = nullptr) {
  sph2d::Sph2dSolver s(case_params(c));
  std::vector<double> t, a;
  for (int k = 0; k <= 40; ++k) {
    s.advance_to(t_end * k / 40);
    t.push_back(s.time());
    a.push_back(s.mode_amplitude(1, sph2d::Parity::Even));
  }
  if (a_max_ratio) *a_max_ratio = *std::max_element(a.begin(), a.end()) / a.front();
  return sph2d::fit_cosh(t, a, 0.0, s_max);
}

class Growth : public ::testing::TestWithParam<Case> {};

TEST_P(Growth, MatchesTheLinearTheory) {
  const Case c = GetParam();
  const linear::LayerModel model = linear::LayerModel::from(case_params(c));
  const double k = c.k_zinf / model.z_inf();
  const double s_lin = linear::growth_rate(model, k, linear::Parity::Even, flux_of(c));
  ASSERT_GT(s_lin, 0.0);
  const sph2d::GrowthFit fit = measure(c, kEfolds / s_lin, 4.0 * s_lin);
  std::printf("alpha0 = %g, %s, k z_inf = %.3f, N = %ld: s = %.4f /t~ against %.4f (%+.2f %%)\n",
              c.alpha0, c.drift ? "drift" : "frozen", c.k_zinf, c.particles, fit.s, s_lin,
              100.0 * (fit.s / s_lin - 1.0));
  EXPECT_NEAR(fit.s / s_lin, 1.0, kGrowthTolerance);
}

INSTANTIATE_TEST_SUITE_P(
    Layer, Growth,
    ::testing::Values(Case{0, false, 0.30, 4096}, Case{0, false, 0.52, 4096},
                      Case{0, false, 0.80, 4096}, Case{1, false, 0.30, 4096},
                      Case{1, false, 0.52, 4096}, Case{1, false, 0.40, 4096},
                      Case{1, true, 0.30, 4096}, Case{1, true, 0.52, 4096},
                      Case{1, true, 0.40, 4096}),
    [](const ::testing::TestParamInfo<Case>& info) {
      const Case& c = info.param;
      return std::string(c.alpha0 > 0 ? (c.drift ? "alpha1_drift" : "alpha1_frozen") : "alpha0") +
             "_kzinf" + std::to_string(int(std::lround(100 * c.k_zinf))) + "_N" +
             std::to_string(c.particles);
    });

// The measured rate converges on the linear theory's as the particles' spacing falls:
// alpha0 = 0, k z_inf = 0.8 (the largest error of the table at N = 4096), N = 1024, 4096,
// 16384: measured -3.9 %, -2.6 %, +1.1 %.
TEST(Growth, RateConvergesWithN) {
  double previous = 1.0;
  for (long n : {1024L, 4096L, 16384L}) {
    const Case c{0, false, 0.80, n};
    const linear::LayerModel model = linear::LayerModel::from(case_params(c));
    const double s_lin = linear::growth_rate(model, c.k_zinf / model.z_inf(),
                                             linear::Parity::Even, linear::Flux::Frozen);
    const double err = std::abs(measure(c, kEfolds / s_lin, 4.0 * s_lin).s / s_lin - 1.0);
    std::printf("N = %ld: |s / s_linear - 1| = %.4f\n", n, err);
    EXPECT_LT(err, previous) << "N = " << n;
    previous = err;
  }
  EXPECT_LT(previous, 0.02);
}

// Beyond the marginal k z_inf = 1 (Ledoux; the frozen field's too) the mode oscillates
// without growing: its amplitude stays below twice the initial one over t~ = 1 (about 6
// dynamical times).
TEST(Growth, StableWavelengthStaysStable) {
  for (const Case c : {Case{0, false, 1.3, 4096}, Case{1, false, 1.3, 4096}}) {
    const linear::LayerModel model = linear::LayerModel::from(case_params(c));
    EXPECT_LE(linear::growth_rate(model, c.k_zinf / model.z_inf(), linear::Parity::Even,
                                  linear::Flux::Frozen), 1e-5);
    double ratio = 0;
    measure(c, 1.0, 10.0, &ratio);
    std::printf("alpha0 = %g, k z_inf = %.2f: the largest amplitude is %.3f times the initial\n",
                c.alpha0, c.k_zinf, ratio);
    EXPECT_LT(ratio, 2.0) << "alpha0 = " << c.alpha0;
  }
}

}  // namespace
