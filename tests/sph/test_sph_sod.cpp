// Isothermal Sod shock tube: the neutral hydro of the SPH (density summation, symmetric
// pressure force, Monaghan viscosity, leapfrog) against the exact isothermal Riemann solution.
// The neutral gas of the layer is isothermal (p = a^2 rho), so the tube is isothermal too:
// rho_L = 1, rho_R = 0.125, v = 0, a = 1, t = 0.2; a left rarefaction and a right shock.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/core/norms.hpp"
#include "solver/sph/density.hpp"
#include "solver/sph/forces.hpp"
#include "solver/sph/integrator.hpp"

using namespace adl::sph;

namespace {

constexpr double kSodL1Tolerance = 1e-2;  // issue 3: L1 = sum|e| / (N max rho) at 800 particles

// Exact solution of the isothermal Riemann problem (sound speed c), e.g. LeVeque 2002 sec. 13.
struct IsothermalRiemann {
  double rl, ul, rr, ur, c;
  double rho_star = 0, u_star = 0;
  // wave function of side K: rarefaction c ln(rho/rho_K), shock c (rho - rho_K)/sqrt(rho rho_K)
  double f(double rho, double rk) const {
    return rho <= rk ? c * std::log(rho / rk) : c * (rho - rk) / std::sqrt(rho * rk);
  }
  void solve() {
    double lo = 1e-12 * std::min(rl, rr), hi = 1e3 * std::max(rl, rr);
    for (int it = 0; it < 200; ++it) {  // f_L + f_R + (u_R - u_L) is increasing in rho
      const double mid = std::sqrt(lo * hi);
      (f(mid, rl) + f(mid, rr) + ur - ul > 0.0 ? hi : lo) = mid;
    }
    rho_star = std::sqrt(lo * hi);
    u_star = 0.5 * (ul + ur) + 0.5 * (f(rho_star, rr) - f(rho_star, rl));
  }
  double density(double x, double t) const {
    const double s = x / t;
    if (s < u_star) {  // left of the contact (there is none in isothermal flow: just u*)
      if (rho_star > rl) return s < ul - c * std::sqrt(rho_star / rl) ? rl : rho_star;
      if (s < ul - c) return rl;
      if (s > u_star - c) return rho_star;
      return rl * std::exp((ul - (s + c)) / c);  // inside the fan u = s + c
    }
    if (rho_star > rr) return s > ur + c * std::sqrt(rho_star / rr) ? rr : rho_star;
    if (s > ur + c) return rr;
    if (s < u_star + c) return rho_star;
    return rr * std::exp(((s - c) - ur) / c);
  }
};

}  // namespace

TEST(SodShockTube, ExactIsothermalRiemannSolverIsConsistent) {
  IsothermalRiemann r{1.0, 0.0, 0.125, 0.0, 1.0};
  r.solve();
  // both sides reach the same (rho*, u*): u* = u_L - f_L = u_R + f_R
  EXPECT_NEAR(r.u_star, r.ul - r.f(r.rho_star, r.rl), 1e-12);
  EXPECT_NEAR(r.u_star, r.ur + r.f(r.rho_star, r.rr), 1e-12);
  EXPECT_GT(r.rho_star, r.rr);
  EXPECT_LT(r.rho_star, r.rl);
  // Rankine-Hugoniot at the right shock: mass flux continuous
  const double S = r.ur + r.c * std::sqrt(r.rho_star / r.rr);
  EXPECT_NEAR(r.rho_star * (r.u_star - S), r.rr * (r.ur - S), 1e-12);
}

TEST(SodShockTube, L1DensityErrorBelow1e2At800Particles) {
  const double a = 1.0, t_end = 0.2;
  IsothermalRiemann exact{1.0, 0.0, 0.125, 0.0, a};
  exact.solve();
  // 800 particles of (nearly) equal mass in [-0.5, 0.5]; 8 fixed particles beyond each end
  const int n_left = 711, n_right = 89, n_wall = 8;
  std::vector<double> z, m;
  std::vector<char> fixed;
  const double dl = 0.5 / n_left, dr = 0.5 / n_right;
  for (int k = n_wall; k > 0; --k) z.push_back(-0.5 - (k - 0.5) * dl), m.push_back(dl), fixed.push_back(1);
  for (int k = 0; k < n_left; ++k) z.push_back(-0.5 + (k + 0.5) * dl), m.push_back(dl), fixed.push_back(0);
  for (int k = 0; k < n_right; ++k)
    z.push_back((k + 0.5) * dr), m.push_back(0.125 * dr), fixed.push_back(0);
  for (int k = 1; k <= n_wall; ++k)
    z.push_back(0.5 + (k - 0.5) * dr), m.push_back(0.125 * dr), fixed.push_back(1);
  const size_t n = z.size();
  std::vector<double> v(n, 0.0), h(n), rho, acc;
  for (size_t k = 0; k < n; ++k) h[k] = 1.2 * (z[k] < 0 ? dl : dr);
  const Viscosity visc{1.0, 2.0};
  const double courant = 0.3;
  auto forces = [&] {
    density_and_smoothing_length(z, m, h, rho, 1.2, 1e-8);
    pressure_acceleration(z, v, m, h, rho, a, visc, acc);
    for (size_t k = 0; k < n; ++k)
      if (fixed[k]) acc[k] = 0.0;
  };
  forces();
  double t = 0.0;
  long steps = 0;
  std::vector<double> v_half(n);
  while (t < t_end) {
    double dt = 1e30;
    for (size_t k = 0; k < n; ++k) dt = std::min(dt, courant * h[k] / (a + std::abs(v[k])));
    dt = std::min(dt, t_end - t);
    for (size_t k = 0; k < n; ++k) v_half[k] = v[k] + 0.5 * dt * acc[k];
    drift(z, v_half, dt);
    for (size_t k = 0; k < n; ++k) v[k] = v_half[k] + 0.5 * dt * acc[k];
    forces();
    for (size_t k = 0; k < n; ++k) v[k] = v_half[k] + 0.5 * dt * acc[k];
    t += dt;
    ++steps;
  }
  std::vector<double> zt, rt, zs, rs;
  for (size_t k = 0; k < n; ++k)
    if (!fixed[k]) zs.push_back(z[k]), rs.push_back(rho[k]);
  for (int k = 0; k <= 20000; ++k) {
    const double x = -0.6 + 1.2 * k / 20000.0;
    zt.push_back(x), rt.push_back(exact.density(x, t_end));
  }
  const adl::ErrorNorms e = adl::error_norms(zs, rs, zt, rt);
  std::printf("Sod (isothermal), %zu particles, %ld steps: L1 = %.3e  L2 = %.3e  Linf = %.3e  "
              "rho* exact = %.5f\n", zs.size(), steps, e.L1, e.L2, e.Linf, exact.rho_star);
  EXPECT_EQ(zs.size(), 800u);
  EXPECT_LT(e.L1, kSodL1Tolerance);
}
