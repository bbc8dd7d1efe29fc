// The ambipolar term alone: ions drifting through a uniform, fixed neutral background follow
// the porous-medium equation dB/dt = k d2(B^3)/dz2, k = 1 / (3 mu0 gamma rho_i rho_n)
// (physics.md), whose Barenblatt solution (time in units of 1/k) is
//   B(z, t) = t^{-1/4} (c - z^2 / (12 t^{1/2}))_+^{1/2}.
// The SPH pieces under test: frozen field (B = Phi n), ion masses eq. (22), drift eq. (24) and
// eq. (23), ion velocity = drift (the neutrals are at rest), Adams-Bashforth 2 positions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "solver/core/norms.hpp"
#include "solver/sph/integrator.hpp"
#include "solver/sph/ions.hpp"
#include "tests/sph/barenblatt.hpp"

using namespace adl::sph;

namespace {

double barenblatt(double z, double t, double c) { return barenblatt::exact(z, t, c); }

struct BarenblattRun {
  double L1 = 0, L1_rel = 0, L1_interior = 0;
  long steps = 0;
};

BarenblattRun run_barenblatt(int n, DriftFormula formula, bool corrected) {
  const double c = 1.0, t0 = 1.0, t1 = 2.0;
  // mu0 = rho_i = rho_n = 1 and gamma = 1/3 make k = 1
  const double mu0 = 1.0, gamma = 1.0 / 3.0, rho_i0 = 1.0, rho_n0 = 1.0;
  barenblatt::Ions ions = barenblatt::initial(n, t0, c, 1.2, rho_i0, rho_n0);
  std::vector<double>&z = ions.z, &flux = ions.flux, &h = ions.h, &mass = ions.mass;
  std::vector<double>&rho_i = ions.rho_i, &rho_n = ions.rho_n;
  std::vector<double> number, B, rho_sum, v(size_t(n), 0.0), v_prev(size_t(n), 0.0), vd;
  DriftInputs in;
  in.gamma_ad = gamma;
  in.mu0 = mu0;
  in.formula = formula;
  in.viscosity = {0.0, 0.0};
  in.gradient_correction = corrected;
  double t = t0, dt_prev = 0.0;
  BarenblattRun r;
  auto evaluate = [&] {
    frozen_field(z, flux, h, number, B, 1.2, 1e-8);
    update_ion_masses(z, h, rho_i, mass, rho_sum);
    drift_velocity(z, h, mass, rho_i, B, v, rho_n, in, vd);
    v = vd;
  };
  evaluate();
  while (t < t1) {
    double dt = 1e30;  // explicit diffusion limit, D = B^2 / (mu0 gamma rho_i rho_n) = 3 k B^2
    for (int k = 0; k < n; ++k) {
      const double D = B[k] * B[k] / (mu0 * gamma * rho_i0 * rho_n0);
      if (D > 0) dt = std::min(dt, 0.4 * h[k] * h[k] / (2.0 * D));
    }
    dt = std::min(dt, t1 - t);
    drift_ab2(z, v, v_prev, dt, dt_prev);
    v_prev = v;
    evaluate();
    t += dt, dt_prev = dt;
    ++r.steps;
  }
  std::vector<double> zr, br;
  for (int k = 0; k <= 4000; ++k) {
    const double x = -5.0 + 10.0 * k / 4000.0;
    zr.push_back(x), br.push_back(barenblatt(x, t1, c));
  }
  if (std::getenv("ADL_DUMP")) for (int k = 0; k < n; k += n / 20) std::printf("  z=%.4f B=%.5f exact=%.5f vd=%.4g\n", z[k], B[k], barenblatt(z[k], t1, c), vd[k]);
  const adl::ErrorNorms e = adl::error_norms(z, B, zr, br);
  r.L1 = e.L1, r.L1_rel = e.L1_rel;
  // interior: inside 70% of the front, away from the degenerate edge where B -> 0
  const double zf1 = std::sqrt(12.0 * c * std::sqrt(t1));
  const adl::ErrorNorms ei = adl::error_norms(z, B, zr, br, {0.7 * zf1, adl::Parity::Symmetric});
  r.L1_interior = ei.L1;
  return r;
}

}  // namespace

// Issue 3: the error falls as the particle number rises. The front is a free edge (no
// boundary ions here); eq. (24) as printed sees only half the gradient there (one-sided sum)
// and its front lags, so the convergence is shown with the normalised gradient
// (sph_gradient_correction) and with eq. (23); the printed eq. (24) is measured below.
constexpr double kBarenblattL1At200 = 5e-3;

TEST(Barenblatt, Eq24WithGradientCorrectionConverges) {
  double previous = 1e30;
  for (int n : {50, 100, 200}) {
    const BarenblattRun r = run_barenblatt(n, DriftFormula::Eq24, true);
    std::printf("Barenblatt eq. (24) corrected: N = %4d  L1 = %.3e  L1_rel = %.3e  "
                "L1(|z|<0.7 z_f) = %.3e  steps = %ld\n", n, r.L1, r.L1_rel, r.L1_interior, r.steps);
    EXPECT_LT(r.L1, previous) << "error must fall as N rises";
    previous = r.L1;
  }
  EXPECT_LT(previous, kBarenblattL1At200);
}

TEST(Barenblatt, Eq23Converges) {
  double previous = 1e30;
  for (int n : {50, 100, 200}) {
    const BarenblattRun r = run_barenblatt(n, DriftFormula::Eq23, false);
    std::printf("Barenblatt eq. (23): N = %4d  L1 = %.3e  L1_rel = %.3e  L1(|z|<0.7 z_f) = %.3e\n",
                n, r.L1, r.L1_rel, r.L1_interior);
    EXPECT_LT(r.L1, previous);
    previous = r.L1;
  }
  EXPECT_LT(previous, kBarenblattL1At200);
}

TEST(Barenblatt, Eq24AsPrintedLagsAtTheFreeFront) {
  // Measured, not hidden: without the correction the front ions move at half speed and pile
  // up; the error does not fall with N. (In the layer the boundary ions complete the sums.)
  const BarenblattRun a = run_barenblatt(100, DriftFormula::Eq24, false);
  const BarenblattRun b = run_barenblatt(100, DriftFormula::Eq24, true);
  std::printf("Barenblatt eq. (24) as printed: N = 100 L1 = %.3e (interior %.3e); corrected %.3e\n",
              a.L1, a.L1_interior, b.L1);
  EXPECT_GT(a.L1, 10.0 * b.L1);
}
