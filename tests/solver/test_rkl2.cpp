// RKL2 super-time-stepping (Meyer, Balsara & Aslam 2012/2014) on the heat equation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/numerics/rkl2.hpp"

using namespace adl;

namespace {
constexpr double kPi = 3.14159265358979323846;
// u_t = u_xx on (0, 1) with u = 0 at both ends, second-order differences.
struct Heat {
  int n;
  double dx;
  explicit Heat(int cells) : n(cells - 1), dx(1.0 / cells) {}
  void operator()(const std::vector<double>& u, std::vector<double>& out) const {
    for (int i = 0; i < n; ++i) {
      const double l = i > 0 ? u[i - 1] : 0.0, r = i + 1 < n ? u[i + 1] : 0.0;
      out[i] = (l - 2.0 * u[i] + r) / (dx * dx);
    }
  }
  double dt_explicit() const { return 0.5 * dx * dx; }
  // The discrete operator's exact decay of sin(k pi x): exp(-4/dx^2 sin^2(k pi dx / 2) t).
  double decay(int k, double t) const {
    const double s = std::sin(k * kPi * dx / 2.0);
    return std::exp(-4.0 / (dx * dx) * s * s * t);
  }
};

double mode_error(int stages_steps, double t_end) {
  const Heat heat(64);
  std::vector<double> u(heat.n);
  for (int i = 0; i < heat.n; ++i) u[i] = std::sin(kPi * (i + 1) * heat.dx);
  const double dt = t_end / stages_steps;
  const int s = rkl2::stages_for(dt, heat.dt_explicit());
  rkl2::Workspace w;
  for (int k = 0; k < stages_steps; ++k) rkl2::step(u, dt, s, heat, w);
  double err = 0.0;
  for (int i = 0; i < heat.n; ++i)
    err = std::max(err, std::abs(u[i] - heat.decay(1, t_end) * std::sin(kPi * (i + 1) * heat.dx)));
  return err;
}
}  // namespace

TEST(Rkl2, StageCountCoversTheStep) {
  for (double ratio : {0.1, 1.0, 2.5, 10.0, 100.0, 1234.5}) {
    const int s = rkl2::stages_for(ratio, 1.0);
    EXPECT_GE(rkl2::max_step(s, 1.0), ratio * (1 - 1e-12));
    if (s > 2) {
      EXPECT_LT(rkl2::max_step(s - 1, 1.0), ratio);  // the smallest such s
    }
  }
}

TEST(Rkl2, SecondOrderInTime) {
  // Steps 100x the explicit limit and more; the error halves the step -> quarter the error.
  const double t_end = 0.05;
  const double e1 = mode_error(8, t_end), e2 = mode_error(16, t_end), e3 = mode_error(32, t_end);
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  std::printf("RKL2 errors %.3e %.3e %.3e, orders %.2f %.2f (dt / dt_explicit = %.0f)\n", e1, e2,
              e3, order1, order2, t_end / 8 / Heat(64).dt_explicit());
  EXPECT_GT(order1, 1.8);
  EXPECT_GT(order2, 1.8);
  EXPECT_LT(e3, 1e-5);
}

TEST(Rkl2, StableFarBeyondTheExplicitLimitForRoughData) {
  // Random data excites every mode; with the stage count from stages_for the max norm must
  // not grow (explicit Euler at this step would blow up by ~(1 + 4 dt/dx^2)^steps).
  const Heat heat(128);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<double> u(heat.n);
  for (auto& x : u) x = uni(rng);
  const double dt = 500.0 * heat.dt_explicit();
  const int s = rkl2::stages_for(dt, heat.dt_explicit());
  EXPECT_EQ(s, 45);  // ceil(sqrt(4 * 500 + 2.25) - 0.5): 45 evaluations instead of 500 steps
  rkl2::Workspace w;
  double previous = 1.0;
  for (int k = 0; k < 20; ++k) {
    rkl2::step(u, dt, s, heat, w);
    double m = 0.0;
    for (double x : u) m = std::max(m, std::abs(x));
    EXPECT_LE(m, previous * (1 + 1e-12)) << "step " << k;
    previous = m;
  }
  EXPECT_LT(previous, 0.5);
}
