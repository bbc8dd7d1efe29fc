// The SPH energy equation (solver/sph/energy.hpp): adiabatic Sod shock tube against the exact
// ideal-gas Riemann solution, total energy conservation of the symmetric form, and the
// implicit cooling update (stiff laws, dt >> cooling time, first-order convergence).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/core/norms.hpp"
#include "solver/physics/thermal.hpp"
#include "solver/sph/density.hpp"
#include "solver/sph/energy.hpp"
#include "solver/sph/forces.hpp"
#include "solver/sph/integrator.hpp"
#include "solver/core/units.hpp"

using namespace adl::sph;

namespace {

// Tolerances (measured values in docs/sph.md, "Energy equation (module)").
constexpr double kSodDensityL1Tolerance = 1e-2;   // L1 = sum|e| / (N max rho), 800 particles
constexpr double kSodPressureL1Tolerance = 1e-2;  // same norm, p
constexpr double kSodVelocityL1Tolerance = 2e-2;  // same norm, v (max|v_ref| = u*)
constexpr double kEnergyDriftTolerance = 1e-5;    // max |E(t) - E(0)| / E(0) over the run
constexpr double kWallImpulseTolerance = 3e-2;    // sum m v vs (p_L - p_R) t, relative
constexpr double kRiemannTolerance = 1e-10;       // exact solver: Rankine-Hugoniot residuals
constexpr double kToroTolerance = 5e-5;           // Toro (2009) table 4.2 values, 5 digits
constexpr double kCoolingRelaxedTolerance = 1e-9;  // |u - u_eq| / u_eq after 5 huge steps
constexpr double kBackwardEulerTolerance = 1e-11;  // Newton vs closed-form backward Euler
constexpr double kOrderLow = 0.9, kOrderHigh = 1.1;  // observed order of the cooling update
constexpr int kMaxIterations = 30;   // bracket + Newton per step (measured at most 15)
constexpr double kRoundOff = 1e-11;  // relative: "no overshoot" allows round-off beyond u_eq

// Exact solution of the ideal-gas Riemann problem (Toro 2009, ch. 4): pressure functions
// f_K(p), p* by bisection of f_L + f_R + u_R - u_L = 0 (increasing in p), then sampling.
struct IdealGasRiemann {
  double rl, ul, pl, rr, ur, pr, g;
  double p_star = 0, u_star = 0;
  double sound(double r, double p) const { return std::sqrt(g * p / r); }
  double f(double p, double rk, double pk) const {
    if (p > pk) {  // shock
      const double A = 2.0 / ((g + 1.0) * rk), B = (g - 1.0) / (g + 1.0) * pk;
      return (p - pk) * std::sqrt(A / (p + B));
    }
    return 2.0 * sound(rk, pk) / (g - 1.0) * (std::pow(p / pk, (g - 1.0) / (2.0 * g)) - 1.0);
  }
  void solve() {
    double lo = 1e-14 * std::min(pl, pr), hi = 1e3 * std::max(pl, pr);
    for (int it = 0; it < 300; ++it) {
      const double mid = std::sqrt(lo * hi);
      (f(mid, rl, pl) + f(mid, rr, pr) + ur - ul > 0.0 ? hi : lo) = mid;
    }
    p_star = std::sqrt(lo * hi);
    u_star = 0.5 * (ul + ur) + 0.5 * (f(p_star, rr, pr) - f(p_star, rl, pl));
  }
  // density behind the wave of side K (shock or rarefaction)
  double rho_star(double rk, double pk) const {
    const double q = p_star / pk, k = (g - 1.0) / (g + 1.0);
    return p_star > pk ? rk * (q + k) / (k * q + 1.0) : rk * std::pow(q, 1.0 / g);
  }
  double shock_speed_right() const {
    return ur + sound(rr, pr) * std::sqrt((g + 1.0) / (2.0 * g) * p_star / pr + (g - 1.0) / (2.0 * g));
  }
  // (rho, v, p) at x / t = s
  void sample(double s, double& r, double& v, double& p) const {
    const double gm = (g - 1.0) / (g + 1.0), e2 = 2.0 / (g - 1.0);
    if (s < u_star) {
      const double cl = sound(rl, pl);
      if (p_star > pl) {
        const double S = ul - cl * std::sqrt((g + 1.0) / (2.0 * g) * p_star / pl + (g - 1.0) / (2.0 * g));
        if (s < S) r = rl, v = ul, p = pl;
        else r = rho_star(rl, pl), v = u_star, p = p_star;
        return;
      }
      const double c_star = cl * std::pow(p_star / pl, (g - 1.0) / (2.0 * g));
      if (s < ul - cl) r = rl, v = ul, p = pl;
      else if (s > u_star - c_star) r = rho_star(rl, pl), v = u_star, p = p_star;
      else {  // inside the left fan
        const double b = 2.0 / (g + 1.0) + gm / cl * (ul - s);
        r = rl * std::pow(b, e2), v = 2.0 / (g + 1.0) * (cl + 0.5 * (g - 1.0) * ul + s);
        p = pl * std::pow(b, 2.0 * g / (g - 1.0));
      }
      return;
    }
    const double cr = sound(rr, pr);
    if (p_star > pr) {
      if (s > shock_speed_right()) r = rr, v = ur, p = pr;
      else r = rho_star(rr, pr), v = u_star, p = p_star;
      return;
    }
    const double c_star = cr * std::pow(p_star / pr, (g - 1.0) / (2.0 * g));
    if (s > ur + cr) r = rr, v = ur, p = pr;
    else if (s < u_star + c_star) r = rho_star(rr, pr), v = u_star, p = p_star;
    else {  // inside the right fan
      const double b = 2.0 / (g + 1.0) - gm / cr * (ur - s);
      r = rr * std::pow(b, e2), v = 2.0 / (g + 1.0) * (-cr + 0.5 * (g - 1.0) * ur + s);
      p = pr * std::pow(b, 2.0 * g / (g - 1.0));
    }
  }
};

IdealGasRiemann sod() {
  IdealGasRiemann r{1.0, 0.0, 1.0, 0.125, 0.0, 0.1, 1.4};
  r.solve();
  return r;
}

struct SodRun {
  adl::ErrorNorms rho, p, v;
  double energy_drift = 0;  // max over steps of |E - E0| / E0
  double momentum = 0;      // sum m v at the end (the walls' impulse)
  long steps = 0;
  size_t particles = 0;
};

// The isothermal tube of test_sph_sod.cpp with the energy equation: 800 particles of nearly
// equal mass (711 left, 89 right) in [-0.5, 0.5], 8 fixed wall particles beyond each end,
// eta = 1.2, Monaghan viscosity (1, 2), kick-drift-kick leapfrog for v and u together.
// u is set from the summation density at t = 0, u = p_side / ((gamma - 1) rho_a), so that the
// initial pressure is exactly the step (no start-up blip at the contact; the sharp-u start,
// u = p_side / ((gamma - 1) rho_side), was measured too: L1 rho 3.26e-3 instead of 3.17e-3).
SodRun run_sod(double t_end) {
  const double gamma = 1.4;
  const IdealGasRiemann exact = sod();
  const int n_left = 711, n_right = 89, n_wall = 8;
  std::vector<double> z, m, p_side;
  std::vector<char> fixed;
  const double dl = 0.5 / n_left, dr = 0.5 / n_right;
  auto add = [&](double zz, double mm, double pp, char f) {
    z.push_back(zz), m.push_back(mm), p_side.push_back(pp), fixed.push_back(f);
  };
  for (int k = n_wall; k > 0; --k) add(-0.5 - (k - 0.5) * dl, dl, 1.0, 1);
  for (int k = 0; k < n_left; ++k) add(-0.5 + (k + 0.5) * dl, dl, 1.0, 0);
  for (int k = 0; k < n_right; ++k) add((k + 0.5) * dr, 0.125 * dr, 0.1, 0);
  for (int k = 1; k <= n_wall; ++k) add(0.5 + (k - 0.5) * dr, 0.125 * dr, 0.1, 1);
  const size_t n = z.size();
  // all work arrays sized once here
  std::vector<double> v(n, 0.0), u(n), h(n), rho(n), p(n), c(n), acc(n), dudt(n), v_half(n), u_half(n);
  for (size_t k = 0; k < n; ++k) h[k] = 1.2 * (z[k] < 0 ? dl : dr);
  density_and_smoothing_length(z, m, h, rho, 1.2, 1e-8);
  for (size_t k = 0; k < n; ++k) u[k] = ideal_gas_energy(rho[k], p_side[k], gamma);
  const Viscosity visc{1.0, 2.0};
  const double courant = 0.3;
  double vsig = 0.0;
  auto rates = [&] {
    density_and_smoothing_length(z, m, h, rho, 1.2, 1e-8);
    ideal_gas_eos(rho, u, gamma, p, c);
    vsig = pressure_energy_rates(z, v, m, h, rho, p, c, visc, acc, dudt);
    for (size_t k = 0; k < n; ++k)
      if (fixed[k]) acc[k] = 0.0, dudt[k] = 0.0;
  };
  rates();
  const double E0 = energy_budget(m, v, u).total();
  SodRun run;
  double t = 0.0;
  while (t < t_end) {
    double dt = 1e30, h_min = 1e30;
    for (size_t k = 0; k < n; ++k) {
      dt = std::min(dt, courant * h[k] / (c[k] + std::abs(v[k])));
      h_min = std::min(h_min, h[k]);
    }
    dt = std::min({dt, courant * h_min / vsig, t_end - t});
    for (size_t k = 0; k < n; ++k) v_half[k] = v[k] + 0.5 * dt * acc[k], u_half[k] = u[k] + 0.5 * dt * dudt[k];
    drift(z, v_half, dt);
    for (size_t k = 0; k < n; ++k) v[k] = v_half[k] + 0.5 * dt * acc[k], u[k] = u_half[k] + 0.5 * dt * dudt[k];
    rates();
    for (size_t k = 0; k < n; ++k) v[k] = v_half[k] + 0.5 * dt * acc[k], u[k] = u_half[k] + 0.5 * dt * dudt[k];
    t += dt;
    ++run.steps;
    run.energy_drift = std::max(run.energy_drift, std::abs(energy_budget(m, v, u).total() - E0) / E0);
  }
  for (size_t k = 0; k < n; ++k) run.momentum += m[k] * v[k];
  density_and_smoothing_length(z, m, h, rho, 1.2, 1e-8);
  ideal_gas_eos(rho, u, gamma, p, c);
  std::vector<double> zs, rs, ps, vs, zt, rt, pt, vt;
  for (size_t k = 0; k < n; ++k)
    if (!fixed[k]) zs.push_back(z[k]), rs.push_back(rho[k]), ps.push_back(p[k]), vs.push_back(v[k]);
  for (int k = 0; k <= 20000; ++k) {
    const double x = -0.6 + 1.2 * k / 20000.0;
    double r, vv, pp;
    exact.sample(x / t_end, r, vv, pp);
    zt.push_back(x), rt.push_back(r), pt.push_back(pp), vt.push_back(vv);
  }
  run.rho = adl::error_norms(zs, rs, zt, rt);
  run.p = adl::error_norms(zs, ps, zt, pt);
  run.v = adl::error_norms(zs, vs, zt, vt);
  run.particles = zs.size();
  return run;
}

const SodRun& sod_run() {
  static const SodRun run = run_sod(0.2);
  return run;
}

}  // namespace

TEST(SphEnergy, IdealGasEquationOfState) {
  const double gamma = 1.4, rho = 0.3, u = 2.5;
  const double p = ideal_gas_pressure(rho, u, gamma);
  EXPECT_DOUBLE_EQ(p, 0.4 * 0.3 * 2.5);
  EXPECT_DOUBLE_EQ(ideal_gas_sound_speed(u, gamma), std::sqrt(gamma * p / rho));
  EXPECT_DOUBLE_EQ(ideal_gas_energy(rho, p, gamma), u);
}

TEST(SphEnergy, ExactRiemannSolverMatchesToroAndRankineHugoniot) {
  const IdealGasRiemann r = sod();
  // Toro (2009) table 4.2, test 1 (Sod): p* = 0.30313, u* = 0.92745, rho*L = 0.42632, rho*R = 0.26557
  EXPECT_NEAR(r.p_star, 0.30313, kToroTolerance);
  EXPECT_NEAR(r.u_star, 0.92745, kToroTolerance);
  EXPECT_NEAR(r.rho_star(r.rl, r.pl), 0.42632, kToroTolerance);
  EXPECT_NEAR(r.rho_star(r.rr, r.pr), 0.26557, kToroTolerance);
  // both sides reach the same u*
  EXPECT_NEAR(r.u_star, r.ul - r.f(r.p_star, r.rl, r.pl), kRiemannTolerance);
  EXPECT_NEAR(r.u_star, r.ur + r.f(r.p_star, r.rr, r.pr), kRiemannTolerance);
  // Rankine-Hugoniot at the right shock (mass, momentum, energy fluxes in the shock frame)
  const double S = r.shock_speed_right(), g = r.g;
  const double r1 = r.rr, u1 = r.ur, p1 = r.pr, r2 = r.rho_star(r.rr, r.pr), u2 = r.u_star, p2 = r.p_star;
  auto E = [&](double rho, double u, double p) { return p / (g - 1.0) + 0.5 * rho * u * u; };
  EXPECT_NEAR(r2 * (u2 - S), r1 * (u1 - S), kRiemannTolerance);
  EXPECT_NEAR(r2 * u2 * (u2 - S) + p2, r1 * u1 * (u1 - S) + p1, kRiemannTolerance);
  EXPECT_NEAR(E(r2, u2, p2) * (u2 - S) + p2 * u2, E(r1, u1, p1) * (u1 - S) + p1 * u1, kRiemannTolerance);
  // the left fan is isentropic: p / rho^gamma constant through it, and it joins continuously
  double rho, v, p;
  const double head = r.ul - r.sound(r.rl, r.pl), tail = r.u_star - r.sound(r.rho_star(r.rl, r.pl), r.p_star);
  r.sample(0.5 * (head + tail), rho, v, p);
  EXPECT_NEAR(p / std::pow(rho, g), r.pl / std::pow(r.rl, g), kRiemannTolerance);
  r.sample(tail - 1e-12, rho, v, p);
  EXPECT_NEAR(rho, r.rho_star(r.rl, r.pl), 1e-9);
}

TEST(SphEnergy, PairRatesConserveMomentumAndEnergy) {
  // A random-ish state: sum m acc = 0 and sum m (v acc + du/dt) = 0 to round-off.
  const size_t n = 60;
  std::vector<double> z(n), v(n), m(n), h(n), rho(n), u(n), p(n), c(n), acc(n), dudt(n);
  for (size_t k = 0; k < n; ++k) {
    z[k] = 0.1 * k + 0.03 * std::sin(3.0 * k);
    v[k] = std::sin(0.7 * k);
    m[k] = 0.1 * (1.0 + 0.2 * std::cos(1.3 * k));
    h[k] = 0.12;
    u[k] = 1.0 + 0.5 * std::sin(0.9 * k);
  }
  density_and_smoothing_length(z, m, h, rho, 1.2, 1e-10);
  ideal_gas_eos(rho, u, 5.0 / 3.0, p, c);
  pressure_energy_rates(z, v, m, h, rho, p, c, Viscosity{1.0, 2.0}, acc, dudt);
  double mom = 0, power = 0, scale = 0;
  for (size_t k = 0; k < n; ++k) {
    mom += m[k] * acc[k];
    power += m[k] * (v[k] * acc[k] + dudt[k]);
    scale += m[k] * (std::abs(v[k] * acc[k]) + std::abs(dudt[k]));
  }
  EXPECT_LT(std::abs(mom), 1e-12 * scale);
  EXPECT_LT(std::abs(power), 1e-12 * scale);
  // viscosity heats: with p = 0 the thermal rate is non-negative everywhere
  std::fill(p.begin(), p.end(), 0.0);
  pressure_energy_rates(z, v, m, h, rho, p, c, Viscosity{1.0, 2.0}, acc, dudt);
  for (size_t k = 0; k < n; ++k) EXPECT_GE(dudt[k], 0.0) << k;
}

TEST(SphEnergy, AdiabaticSodL1Below1e2At800Particles) {
  const SodRun& r = sod_run();
  std::printf("Sod (adiabatic, gamma 1.4), %zu particles, %ld steps: L1 rho = %.3e  p = %.3e  v = %.3e  "
              "(L2 rho %.3e, Linf rho %.3e)\n",
              r.particles, r.steps, r.rho.L1, r.p.L1, r.v.L1, r.rho.L2, r.rho.Linf);
  EXPECT_EQ(r.particles, 800u);
  EXPECT_LT(r.rho.L1, kSodDensityL1Tolerance);
  EXPECT_LT(r.p.L1, kSodPressureL1Tolerance);
  EXPECT_LT(r.v.L1, kSodVelocityL1Tolerance);
}

TEST(SphEnergy, AdiabaticSodConservesTotalEnergy) {
  const SodRun& r = sod_run();
  // the momentum is not conserved: the fixed walls push with p_L and p_R, sum m v = (p_L - p_R) t
  // (measured 1.9% above it: the M4 lattice over-estimate of gradients at eta = 1.2, docs/sph.md)
  const double impulse = (1.0 - 0.1) * 0.2;
  std::printf("Sod (adiabatic): max |E - E0| / E0 = %.3e over %ld steps, sum m v = %.5f "
              "(walls' impulse %.5f)\n", r.energy_drift, r.steps, r.momentum, impulse);
  EXPECT_LT(r.energy_drift, kEnergyDriftTolerance);
  EXPECT_NEAR(r.momentum, impulse, kWallImpulseTolerance * impulse);
}

TEST(SphEnergy, StiffCoolingRelaxesWithoutOvershootAtHugeSteps) {
  // Omega = L0 [(u/u_eq)^4 - 1]: cooling ~ T^4 against a constant heating (as lines against
  // cosmic rays); linearised relaxation time t_c = 1 / (dOmega/du)(u_eq) = u_eq / (4 L0).
  const double u_eq = 2.0, L0 = 3.0e5, t_c = u_eq / (4.0 * L0), dt = 1e3 * t_c;
  const CoolingFunction omega = [&](double, double u) { return L0 * (std::pow(u / u_eq, 4) - 1.0); };
  for (double u0 : {100.0 * u_eq, 1.01 * u_eq, 0.99 * u_eq, 1e-3 * u_eq}) {
    double u = u0;
    for (int step = 0; step < 5; ++step) {
      const ThermalStepResult s = implicit_thermal_step(u, 0.0, dt, 1.0, omega);
      EXPECT_GT(s.u, 0.0);
      EXPECT_FALSE(s.floored);
      EXPECT_LT(s.iterations, kMaxIterations);
      // no overshoot: stays on the side it started, and gets closer
      EXPECT_GE((s.u - u_eq) * (u0 > u_eq ? 1.0 : -1.0), -kRoundOff * u_eq) << "u0 " << u0 << " step " << step;
      EXPECT_LE(std::abs(s.u - u_eq), std::abs(u - u_eq) + kRoundOff * u_eq) << "u0 " << u0 << " step " << step;
      u = s.u;
    }
    EXPECT_LT(std::abs(u - u_eq) / u_eq, kCoolingRelaxedTolerance) << "u0 " << u0;
  }
  // an adiabatic expansion rate that would take u negative explicitly (dt du_ad = -10 u)
  const ThermalStepResult s = implicit_thermal_step(u_eq, -10.0 * u_eq / dt, dt, 1.0, omega);
  EXPECT_GT(s.u, 0.0);
  EXPECT_LT(s.u, u_eq);
}

TEST(SphEnergy, ImplicitCoolingIsFirstOrderToTheExponential) {
  // Linear law Omega = (u - u_eq)/t_c plus a constant heating rate du_ad:
  // exact u(t) = u_inf + (u0 - u_inf) exp(-t/t_c), u_inf = u_eq + t_c du_ad.
  const double u_eq = 1.0, t_c = 1e-3, du_ad = 200.0, u0 = 5.0, T = 2.0 * t_c;
  const double u_inf = u_eq + t_c * du_ad;
  const CoolingFunction omega = [&](double, double u) { return (u - u_eq) / t_c; };
  const double exact = u_inf + (u0 - u_inf) * std::exp(-T / t_c);
  std::vector<double> err;
  for (int n : {16, 32, 64, 128, 256}) {
    const double dt = T / n;
    double u = u0, u_be = u0;
    for (int k = 0; k < n; ++k) {
      u = implicit_thermal_step(u, du_ad, dt, 1.0, omega).u;
      u_be = (u_be + dt * du_ad + dt * u_eq / t_c) / (1.0 + dt / t_c);  // closed form
    }
    EXPECT_NEAR(u, u_be, kBackwardEulerTolerance * u_be) << n;
    err.push_back(std::abs(u - exact));
  }
  for (size_t k = 1; k < err.size(); ++k) {
    const double order = std::log2(err[k - 1] / err[k]);
    std::printf("implicit cooling: dt = T/%d  error %.3e  order %.3f\n", 16 << k, err[k], order);
    EXPECT_GT(order, kOrderLow);
    EXPECT_LT(order, kOrderHigh);
  }
  // and dt = 1e3 t_c in one step lands within 1e-3 of the equilibrium, from above
  const double u1 = implicit_thermal_step(u0, du_ad, 1e3 * t_c, 1.0, omega).u;
  EXPECT_GT(u1, u_inf);
  EXPECT_LT((u1 - u_inf) / (u0 - u_inf), 1.0 / 1000.0);
}

TEST(SphEnergy, ThermalModuleCoolingInCodeUnitsReachesEquilibriumTemperature) {
  // The referenced net cooling of thermal.hpp at n(H2) = 1e3 cm^-3 in the paper's code units.
  const adl::thermal::ThermalConfig cfg;
  const adl::CodeUnits units = adl::CodeUnits::paper();
  const double n = 1e3, T_eq = adl::thermal::equilibrium_temperature(n, cfg);
  const double rho = n * 1e6 * cfg.mu * adl::si::m_H / units.density;  // code units
  const double u_per_K = cfg.specific_heat_v() / (units.velocity * units.velocity);
  const CoolingFunction omega = cooling_in_code_units(cfg, units);
  EXPECT_NEAR(omega(rho, T_eq * u_per_K), 0.0,
              1e-6 * std::abs(omega(rho, 2.0 * T_eq * u_per_K)));
  // relaxation time at equilibrium (about 2.7e4 yr here) and steps of 1e3 times it
  const double u_eq = T_eq * u_per_K, du = 1e-4 * u_eq;
  const double t_c = 1.0 / ((omega(rho, u_eq + du) - omega(rho, u_eq - du)) / (2.0 * du));
  const double dt = 1e3 * t_c;
  std::printf("thermal: T_eq = %.4f K at n = 1e3, relaxation time %.3e [t] = %.3e yr\n", T_eq, t_c,
              t_c * units.time / adl::si::yr);
  for (double T0 : {100.0, 3.0}) {
    double u = T0 * u_per_K;
    for (int step = 0; step < 6; ++step) {
      const double u_new = implicit_thermal_step(u, 0.0, dt, rho, omega).u;
      EXPECT_GT(u_new, 0.0);
      EXPECT_GE((u_new - u_eq) * (T0 > T_eq ? 1.0 : -1.0), -kRoundOff * u_eq) << "T0 " << T0 << " step " << step;
      u = u_new;
    }
    EXPECT_NEAR(u / u_per_K, T_eq, 1e-6 * T_eq) << "T0 " << T0;
  }
}

TEST(SphEnergy, ParticleUpdateAndBudget) {
  // implicit_thermal_update applies the step per particle with its own law; energy_budget sums.
  std::vector<double> u{1.0, 4.0, 9.0}, du{0.0, 0.0, 0.0}, rho{1.0, 1.0, 1.0}, m{1.0, 2.0, 3.0},
      v{1.0, -1.0, 2.0};
  const ParticleCoolingFunction omega = [](size_t a, double, double x) { return 1e6 * (x - double(a + 1)); };
  const int it = implicit_thermal_update(u, du, rho, 1.0, omega);
  EXPECT_GT(it, 0);
  for (size_t a = 0; a < 3; ++a) EXPECT_NEAR(u[a], double(a + 1), 1e-5) << a;
  const EnergyBudget e = energy_budget(m, v, u);
  EXPECT_NEAR(e.kinetic, 0.5 * (1.0 + 2.0 + 12.0), 1e-14);
  EXPECT_NEAR(e.thermal, 1.0 * u[0] + 2.0 * u[1] + 3.0 * u[2], 1e-14);
  EXPECT_DOUBLE_EQ(e.total(), e.kinetic + e.thermal);
}
