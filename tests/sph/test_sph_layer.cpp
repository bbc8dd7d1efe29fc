// The two-fluid SPH of the layer (paper section 3): equilibrium, conservation, comparison with
// the finite-difference solution, eq. (23) against eq. (24), time-step criteria, hard cases.
// Particle numbers and times are kept small so the whole file runs in well under a minute;
// the full paper run (N = 1000, t = 5.65e4 yr) is measured in docs/sph.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <string>

#include "solver/fd/fd_solver.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/core/norms.hpp"
#include "solver/sph/sph_solver.hpp"
#include "solver/sph/threads.hpp"

using namespace adl;

namespace {

constexpr double kEquilibriumDensityTol = 1e-2;  // issue 3: central density within 1%
constexpr double kRelaxedProfileTol = 3e-2;      // relaxed rho_c against eq. (20), N = 400

Params layer_params(long n) {
  Params p;
  p.set("sph_particles", double(n));
  return p;
}

// the same run to t~ for each value of one parameter (steps: each run's step count)
std::vector<Profile> runs_over(Params p, const char* name, const std::vector<double>& values,
                               double t_tilde, std::vector<long>* steps = nullptr) {
  std::vector<Profile> out;
  for (double v : values) {
    p.set(name, v);
    sph::SphSolver s(p);
    s.advance_to(t_tilde);
    out.push_back(s.profile());
    if (steps) steps->push_back(s.diagnostics().steps);
  }
  return out;
}

// the message of the run's stop before t~ (empty, and a failure, if it does not stop)
std::string stop_message(const Params& p, double t_tilde) {
  sph::SphSolver s(p);
  try {
    s.advance_to(t_tilde);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a stop before t~ = " << t_tilde;
  return {};
}

// L1_rel of B over |z| <= 3 z_inf between two SPH profiles
double b_difference(const Profile& a, const Profile& ref, const Params& p) {
  const double z_inf_tilde = 1.0 + p.real("alpha0");
  return error_norms(a.z, a.B, ref.z, ref.B, {3.0 * z_inf_tilde, Parity::Symmetric}).L1_rel;
}

}  // namespace

TEST(SphLayer, SetUpFollowsEq20AndUnits) {
  const Params p = layer_params(400);
  sph::SphSolver s(p);
  const auto& c = s.config();
  // code units: rho0 ~ 1e-3 [rho] and a ~ 0.3 [v] as the paper says (physics.md values)
  EXPECT_NEAR(c.rho0, 1.7e-14 / 1.505e-11, 2e-6);
  EXPECT_NEAR(c.sound_speed, 300.0 / 948.1, 1e-4);
  // z_inf = (1 + alpha0) tilde length units
  EXPECT_NEAR(c.z_inf * c.code.length / c.tilde.length, 2.0, 1e-12);
  const Diagnostics d = s.diagnostics();
  std::printf("relaxed layer N = 400: rho_c~ = %.5f (eq. 20: 0.5), B_c~ = %.5f (0.70711), "
              "neutral mass = %.6f sigma_inf, relax steps = %ld\n",
              d.get("rho_c"), d.get("B_c"), d.get("neutral_mass"), s.relax_steps());
  EXPECT_NEAR(d.get("rho_c") / 0.5, 1.0, kRelaxedProfileTol);
  EXPECT_NEAR(d.get("B_c") / std::sqrt(0.5), 1.0, kRelaxedProfileTol);
  // total neutral column: 2 tanh(4.5) in the cloud plus the boundary regions' eq. (20) mass
  EXPECT_NEAR(d.get("neutral_mass"), 2.0 * std::tanh(4.5), 1e-2);
  EXPECT_EQ(d.get("bared_events"), 0.0);
}

TEST(SphLayer, DriftOffLayerHoldsForThreeSoundCrossingTimes) {
  Params p = layer_params(400);
  p.set("sph_drift", 0.0);
  p.set("sph_courant", 0.3);
  sph::SphSolver s(p);
  const auto& c = s.config();
  const double t_cross = c.z_inf / c.sound_speed * c.code.time / c.tilde.time;  // in t~
  const Diagnostics d0 = s.diagnostics();
  double worst = 0.0;
  for (int k = 1; k <= 6; ++k) {
    s.advance_to(3.0 * t_cross * k / 6);
    worst = std::max(worst, std::abs(s.diagnostics().get("rho_c") / d0.get("rho_c") - 1.0));
  }
  const Diagnostics d = s.diagnostics();
  std::printf("drift off, 3 sound-crossing times (t~ = %.3f, %ld steps): max |rho_c/rho_c0 - 1| "
              "= %.2e, com z~ = %.2e, flux change = %.2e\n", s.time(), d.steps, worst,
              d.get("com_z"), d.get("flux") / d0.get("flux") - 1.0);
  EXPECT_LT(worst, kEquilibriumDensityTol);
  EXPECT_LT(std::abs(d.get("com_z")), 1e-6);
  EXPECT_EQ(d.get("neutral_mass"), d0.get("neutral_mass"));
}

// The grid reference of the SPH's set-up: the dynamic grid (same equations, neutral inertia
// kept) with the layer truncated at 4.5 z_inf and the initial field held there (issue 4).
Profile truncated_grid_reference(const Params& p, double t_tilde) {
  Params q = p;
  q.set("grid_edge", std::string("truncated"));
  auto grid = std::make_unique<GridSolver>(GridConfig::from(q));
  grid->advance_to(t_tilde);
  return grid->profile();
}

double b_error(const sph::SphSolver& s, const Profile& ref, const Params& p) {
  const Profile q = s.profile();
  const double z_inf_tilde = 1.0 + p.real("alpha0");
  return error_norms(q.z, q.B, ref.z, ref.B, {3.0 * z_inf_tilde, Parity::Symmetric}).L1_rel;
}

TEST(SphLayer, PaperRunMatchesTheConvergedSolutionsAndConvergesWithN) {
  // Issue 3: the paper's run (N = 1000, alpha0 = 1, t = 5.65e4 yr), ion B(z) within 2%
  // (L1 relative, |z| <= 3 z_inf) of the converged finite-difference solution, and the error
  // falling with N. Measured (docs/validation.md): against the truncated grid 2.0e-2, 7.1e-3,
  // 2.5e-3 at N = 250, 500, 1000 (observed order 1.5); against fd 3.9e-3 at N = 1000.
  constexpr double kIssueBTol = 2e-2;      // issue 3, against the converged fd solution
  constexpr double kPaperRunBTol = 5e-3;   // what the method gives at N = 1000, with margin
  constexpr double kPaperRunRhoTol = 2e-3; // rho(z), same norm (measured 4.6e-4)
  constexpr double kMinOrder = 1.0;        // observed order 250 -> 1000 (measured 1.5)
  // flux: what each ion carries plus what left with the escaped ions is exact; the integral
  // with the paper's ion volumes m_b / rho_i,b (eq. 22) plus the escaped flux holds to 1e-3 at
  // N = 1000 (measured 1.5e-4), to 5e-3 at N = 250 and 500 (measured 5.0e-4, 6.3e-4)
  constexpr double kFluxTol = 1e-3, kCoarseFluxTol = 5e-3;
  Params p = layer_params(1000);
  const double t_end = 5.65e4 * si::yr / p.tilde_units().time;  // t~ = 1.0504
  const Profile grid_ref = truncated_grid_reference(p, t_end);
  FdSolver fd(FdConfig::from(p));
  fd.advance_to(t_end);
  const Profile fd_ref = fd.profile();
  std::vector<double> errors;
  for (long n : {250L, 500L, 1000L}) {
    p.set("sph_particles", double(n));
    const auto t0 = std::chrono::steady_clock::now();
    sph::SphSolver s(p);
    const Diagnostics d0 = s.diagnostics();
    s.advance_to(t_end);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Diagnostics d = s.diagnostics();
    const double e = b_error(s, grid_ref, p);
    errors.push_back(e);
    const double flux_change =
        (d.get("flux") + d.get("flux_escaped")) / (d0.get("flux") + d0.get("flux_escaped")) - 1.0;
    std::printf("N = %ld to 5.65e4 yr: B L1_rel vs truncated grid %.3e, vs fd %.3e; %ld steps, "
                "%.0f escaped ions, flux integral + escaped %+.1e, %.2f s\n", n, e,
                b_error(s, fd_ref, p), d.steps, d.get("escaped"), flux_change, wall);
    EXPECT_EQ(d.get("neutral_mass"), d0.get("neutral_mass"));  // masses never change: exact
    EXPECT_NEAR(d.get("flux_carried") + d.get("flux_escaped"),
                d0.get("flux_carried") + d0.get("flux_escaped"), 1e-12 * d0.get("flux_carried"));
    EXPECT_NEAR(flux_change, 0.0, n >= 1000 ? kFluxTol : kCoarseFluxTol) << n;
    if (n == 1000) {
      EXPECT_LT(b_error(s, fd_ref, p), kIssueBTol);
      EXPECT_LT(e, kPaperRunBTol);
      const Profile q = s.profile();
      const double e_rho =
          error_norms(q.z, q.rho, grid_ref.z, grid_ref.rho, {6.0, Parity::Symmetric}).L1_rel;
      std::printf("N = 1000: rho L1_rel vs truncated grid %.3e\n", e_rho);
      EXPECT_LT(e_rho, kPaperRunRhoTol);
      EXPECT_GT(d.get("escaped"), 0.0);  // the flux leaves through the edge with its ions
    }
  }
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  const double order = std::log2(errors[0] / errors[2]) / 2.0;
  std::printf("observed order 250 -> 1000: %.2f\n", order);
  EXPECT_GT(order, kMinOrder);
}

TEST(SphLayer, Eq23AgainstEq24OnTheSameRun) {
  // Both drift formulas on the paper's set-up to t~ = 0.1, against the truncated grid.
  // Measured: eq. (24) 9.2e-4, eq. (23) 4.3e-4 (eq. 23 later blows its edge out: docs/sph.md).
  constexpr double kEarlyBTol = 3e-3;
  Params p = layer_params(1000);
  const Profile ref = truncated_grid_reference(p, 0.1);
  for (const char* formula : {"eq24", "eq23"}) {
    p.set("sph_drift_formula", std::string(formula));
    sph::SphSolver s(p);
    s.advance_to(0.1);
    const double e = b_error(s, ref, p);
    std::printf("N = 1000, %s, t~ = 0.1: B L1_rel vs truncated grid %.3e; com z~ %.2e\n",
                formula, e, s.diagnostics().get("com_z"));
    EXPECT_LT(e, kEarlyBTol) << formula;
  }
}

TEST(SphLayer, FluxIntegralHeldWhileNoIonLeaves) {
  // Issue 3: the flux integral of B dz over the ions (m_b B_b / rho_i,b, the paper's ion
  // volumes with the masses of eq. 22) conserved to 1e-3 while no ion is bared. With the
  // default edge the first ion leaves at the first step (the flux goes out through the edge,
  // budgeted in PaperRunMatches...), so the check runs with the edge ions frozen in
  // (sph_edge_ions=freeze, zero-gradient boundary field): no ion leaves, to t~ = 0.1.
  constexpr double kFluxTol = 1e-3;
  Params p = layer_params(1000);
  p.set("sph_edge_ions", std::string("freeze"));
  p.set("sph_boundary_field", std::string("constant"));
  sph::SphSolver s(p);
  const Diagnostics d0 = s.diagnostics();
  double worst = 0.0;
  for (int k = 1; k <= 40; ++k) {  // every 2.5e-3 t~ (about every other step)
    s.advance_to(0.1 * k / 40);
    worst = std::max(worst, std::abs(s.diagnostics().get("flux") / d0.get("flux") - 1.0));
  }
  const Diagnostics d = s.diagnostics();
  std::printf("edge ions frozen, N = 1000, to t~ = %.3f (%ld steps): flux integral held to "
              "%.2e, %g ions escaped\n", s.time(), d.steps, worst, d.get("escaped"));
  ASSERT_EQ(d.get("escaped"), 0.0);
  EXPECT_EQ(d.get("flux_carried"), d0.get("flux_carried"));  // sum of Phi: exact
  EXPECT_LT(worst, kFluxTol);
}

TEST(SphLayer, FastModesMatchDiffusionModeWithStepsFarAboveTheExplicitLimit) {
  // sph_timestep=implicit (the default: SBDF2 with the drift's banded Jacobian) and rkl2 (the
  // drift super-time-stepped, Meyer, Balsara & Aslam 2014): the step is set by the
  // hydrodynamic terms only. Each must give the field of the explicit diffusion-mode run
  // (step C h^2/2D) with far fewer steps.
  constexpr double kModesBTol = 5e-4;      // against diffusion mode, B L1_rel
  constexpr double kMinStepRatio = 5.0;    // diffusion-mode steps / fast-mode steps
  Params p = layer_params(1000);
  p.set("sph_timestep", std::string("diffusion"));
  sph::SphSolver explicit_run(p);
  explicit_run.advance_to(0.1);
  const Diagnostics de = explicit_run.diagnostics();
  const Profile pe = explicit_run.profile();
  const double z_inf_tilde = 1.0 + p.real("alpha0");
  for (const char* mode : {"implicit", "rkl2"}) {
    p.set("sph_timestep", std::string(mode));
    sph::SphSolver run(p);
    run.advance_to(0.1);
    const Diagnostics d = run.diagnostics();
    const Profile pr = run.profile();
    const double diff =
        error_norms(pr.z, pr.B, pe.z, pe.B, {3.0 * z_inf_tilde, Parity::Symmetric}).L1_rel;
    std::printf("N = 1000, t~ = 0.1: %s %ld steps (%.0f RKL2 stages), diffusion mode %ld steps; "
                "B against diffusion L1_rel = %.2e\n", mode, d.steps, d.get("rkl2_stages"),
                de.steps, diff);
    EXPECT_LT(diff, kModesBTol) << mode;
    EXPECT_LT(double(d.steps) * kMinStepRatio, double(de.steps)) << mode;
    EXPECT_NEAR(d.get("flux_carried") + d.get("flux_escaped"),
                de.get("flux_carried") + de.get("flux_escaped"), 1e-12 * de.get("flux_carried"));
  }
}

TEST(SphLayer, ImplicitStepErrorIsSmallAgainstTheSpatialError) {
  // The same run with the Courant number cut 16x: at the default C = 0.6 the step adds a
  // small part of the error that N = 500 has against the converged grid (5.98e-3 at t~ = 1,
  // docs/validation.md). The difference does fall with C (printed), but not at a clean order:
  // the escape events at the edge fall on the step grid. The SBDF2 step itself is second
  // order (test_sph_implicit, Barenblatt).
  constexpr double kStepErrorTol = 3e-4;  // B L1_rel, C = 0.6 against C = 0.0375, t~ = 0.1
  const Params p = layer_params(500);
  std::vector<long> steps;
  const std::vector<Profile> runs = runs_over(p, "sph_courant", {0.6, 0.3, 0.0375}, 0.1, &steps);
  const double e1 = b_difference(runs[0], runs[2], p), e2 = b_difference(runs[1], runs[2], p);
  std::printf("N = 500, t~ = 0.1, implicit: C = 0.6 / 0.3 (%ld / %ld steps) against C = 0.0375 "
              "(%ld steps): B L1_rel %.2e %.2e\n", steps[0], steps[1], steps[2], e1, e2);
  EXPECT_LT(e1, kStepErrorTol);
  EXPECT_LT(e2, e1);
}

TEST(SphLayer, ImplicitJacobianReuseKeepsTheResult) {
  // sph_jacobian_reuse: a Jacobian of up to 8 (default) or 16 steps ago, scaled to the step,
  // keeps SBDF2 consistent; the field must match the fresh-Jacobian run far below the error
  // against the grid (6e-3 at N = 500, docs/validation.md)
  constexpr double kReuseBTol = 1e-5;  // B L1_rel, reuse 8 and 16 against reuse 1 (measured 2.9e-7, 6.0e-7)
  const Params p = layer_params(500);
  const std::vector<Profile> runs = runs_over(p, "sph_jacobian_reuse", {1.0, 8.0, 16.0}, 0.3);
  const auto diff = [&](const Profile& r) { return b_difference(r, runs[0], p); };
  std::printf("N = 500, t~ = 0.3: B with the Jacobian reused 8 / 16 steps against every step: "
              "L1_rel %.2e / %.2e\n", diff(runs[1]), diff(runs[2]));
  EXPECT_LT(diff(runs[1]), kReuseBTol);
  EXPECT_LT(diff(runs[2]), kReuseBTol);
}

TEST(SphLayer, ImplicitHardCaseFastDiffusion) {
  // alpha0 = 10 and C x 0.01 (the drift 100x faster against the dynamics): the rkl2 mode
  // needs 30+ stages a step there; the implicit step needs one solve. It must finish, keep its
  // books and converge to the diffusion mode's field as the step falls. Measured: 9 steps to
  // t~ = 0.3 (C = 0.6) differ by 4.8e-3 (the fast initial transient in 9 steps), 29 steps
  // (C = 0.15) by 6.2e-4.
  constexpr double kDefaultStepTol = 1e-2;  // B L1_rel against diffusion mode, C = 0.6
  constexpr double kQuarterStepTol = 1e-3;  // the same at C = 0.15
  Params p = layer_params(500);
  p.set("alpha0", 10.0);
  p.set("ion_c", 7.5e-17);
  p.set("sph_timestep", std::string("diffusion"));
  sph::SphSolver e(p);
  e.advance_to(0.3);
  const Profile pe = e.profile();
  p.set("sph_timestep", std::string("implicit"));
  std::vector<long> steps;
  const std::vector<Profile> runs = runs_over(p, "sph_courant", {0.6, 0.15}, 0.3, &steps);
  const double d1 = b_difference(runs[0], pe, p), d2 = b_difference(runs[1], pe, p);
  std::printf("alpha0 = 10, C x 0.01, N = 500, t~ = 0.3: implicit %ld / %ld steps (C = 0.6 / "
              "0.15; diffusion mode %ld): B against diffusion mode %.2e / %.2e\n", steps[0],
              steps[1], e.diagnostics().steps, d1, d2);
  EXPECT_LT(d1, kDefaultStepTol);
  EXPECT_LT(d2, kQuarterStepTol);
  sph::SphSolver s(p);  // books
  const Diagnostics d0 = s.diagnostics();
  s.advance_to(0.3);
  const Diagnostics d = s.diagnostics();
  EXPECT_NEAR(d.get("flux_carried") + d.get("flux_escaped"),
              d0.get("flux_carried") + d0.get("flux_escaped"), 1e-12 * d0.get("flux_carried"));
}

TEST(SphLayer, BoundaryIonsAtTheEdgeVolumeHoldTheResolvedEdge) {
  // alpha0 = 10, C x 0.01, eps' = 0 at N = 16000 (stability matrix): the edge ions drift at
  // ~2000 a and leave about one a step. With the boundary ions at the spacing of the two
  // outermost ions (edge_pair), a close pair there after an escape packs them, the edge ion's
  // n and B rise and drive it out: the step collapses at t~ = 0.014 (measured; also with the
  // explicit diffusion mode, so the semi-discrete edge, not the time integrator). At the edge
  // ion's own volume (edge_volume, default) they move rigidly with it: measured 24 steps to
  // t~ = 0.03, 42 ions escaped, the step then 0.78 x the first.
  constexpr double kStepKeptTol = 0.2;  // last allowed step / first: no collapse
  Params p = layer_params(16000);
  p.set("alpha0", 10.0);
  p.set("ion_c", 7.5e-17);
  p.set("ion_c_prime", 0.0);
  constexpr double kT = 0.03;
  sph::SphSolver s(p);
  const Diagnostics d0 = s.diagnostics();
  s.step(1e30);
  const double dt_first = s.diagnostics().dt;
  s.advance_to(kT);
  s.step(1e30);  // the step the criteria allow now
  const Diagnostics d1 = s.diagnostics();
  const double ratio = d1.dt / dt_first;
  std::printf("N = 16000, alpha0 = 10, C x 0.01: edge_volume to t~ = %.2f in %ld steps, %g "
              "ions escaped, step now %.2f x the first\n", kT, d1.steps, d1.get("escaped"), ratio);
  EXPECT_GT(ratio, kStepKeptTol);
  EXPECT_GT(d1.get("escaped"), 10.0);  // the hard part: ions leave through the edge
  EXPECT_NEAR(d1.get("flux_carried") + d1.get("flux_escaped"),
              d0.get("flux_carried") + d0.get("flux_escaped"), 1e-12 * d0.get("flux_carried"));
  p.set("sph_boundary_spacing", std::string("edge_pair"));
  const std::string stop = stop_message(p, kT);
  std::printf("edge_pair: %s\n", stop.c_str());
  EXPECT_NE(stop.find("the time step fell"), std::string::npos) << stop;
  EXPECT_NE(stop.find("(cloud ion 1 from the layer's edge)"), std::string::npos) << stop;
}

TEST(SphLayer, TimestepCriteriaReportedAndPaperModeIsAlfvenLimited) {
  Params p = layer_params(200);
  p.set("sph_timestep", std::string("diffusion"));
  sph::SphSolver diffusion(p);
  p.set("sph_timestep", std::string("paper"));
  sph::SphSolver paper(p);
  diffusion.step(1e30);
  paper.step(1e30);
  const Diagnostics dd = diffusion.diagnostics(), dp = paper.diagnostics();
  std::printf("N = 200 first step: diffusion mode dt~ = %.3e (%s), paper mode dt~ = %.3e (%s); "
              "terms: sound %.3e, magnetosonic %.3e, diffusion %.3e, ion Alfven %.3e\n", dd.dt,
              dd.limiter.c_str(), dp.dt, dp.limiter.c_str(), dd.get("dt_sound"),
              dd.get("dt_magnetosonic"), dd.get("dt_diffusion"), dp.get("dt_alfven_ion"));
  EXPECT_EQ(dd.limiter, "diffusion h^2/2D");
  EXPECT_EQ(dp.limiter, "ion Alfven h/v_A");
  EXPECT_GT(dd.dt / dp.dt, 20.0);  // physics.md: 4.9e6 vs 3.1e4 steps at N = 1000
  // a run that would exceed sph_max_steps stops at once with the cause
  p.set("sph_max_steps", 1000.0);
  const std::string msg = stop_message(p, 1.0);
  EXPECT_NE(msg.find("sph_max_steps"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ion Alfven"), std::string::npos) << msg;
}

// Hard cases: the run finishes, or stops with a message that names the cause.
void run_hard_case(Params p, double t_end, const char* what) {
  sph::SphSolver s(p);
  try {
    s.advance_to(t_end);
    const Diagnostics d = s.diagnostics();
    std::printf("%s: finished t~ = %.3f in %ld steps; bared %g, escaped %g, envelope %g, flux "
                "escaped %.3e, rho_c~ = %.4f\n", what, s.time(), d.steps, d.get("bared_events"),
                d.get("escaped"), d.get("envelope"), d.get("flux_escaped"), d.get("rho_c"));
    EXPECT_TRUE(std::isfinite(d.get("rho_c")));
  } catch (const std::runtime_error& e) {
    std::printf("%s: stopped at t~ = %.3f: %s\n", what, s.time(), e.what());
    EXPECT_EQ(std::string(e.what()).rfind("sph: ", 0), 0u) << e.what();
  }
}

TEST(SphLayer, HardCaseNoEpsPrime) {
  Params p = layer_params(400);
  p.set("ion_c_prime", 0.0);
  run_hard_case(p, 5.65e4 * si::yr / p.tilde_units().time, "eps' = 0");
}

TEST(SphLayer, HardCaseWeakFieldRunsStably) {
  // alpha0 = 0.1 (weak field, little drag to damp the neutrals): with the paper's C = 0.8 at
  // h = 2 spacings the neutrals' leapfrog rings and the run is stopped at t~ = 0.034 (found by
  // the stability matrix); the default C = 0.6 must run it (measured: to t~ = 1, 832 steps).
  Params p = layer_params(1000);
  p.set("alpha0", 0.1);
  sph::SphSolver s(p);
  s.advance_to(0.3);
  const Diagnostics d = s.diagnostics();
  std::printf("alpha0 = 0.1, N = 1000: t~ = 0.3 in %ld steps, rho_c~ = %.4f\n", d.steps,
              d.get("rho_c"));
  EXPECT_TRUE(std::isfinite(d.get("rho_c")));
  p.set("sph_courant", 0.8);  // the leapfrog instability at C = 0.8 must be detected
  const std::string msg = stop_message(p, 0.3);
  EXPECT_NE(msg.find("lower sph_courant"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("edge treatment"), std::string::npos) << msg;  // an inner ion (231st)
}

TEST(SphLayer, UnstableStepNextToTheEdgeNamesTheEdge) {
  // Edge ions frozen with the envelope field (docs/sph.md, known limits): the outermost cloud
  // ion's B rings at t~ = 0.65 (measured; a lower sph_courant stops too) on a drift Jacobian
  // kept 8 steps while the ions pile up against the frozen ones. The implicit drift has no
  // h^2/2D limit, so the stop must not claim the drift kept one; it must place the ion at the
  // edge, name the edge treatment and offer a fresh Jacobian, with which the run finishes.
  Params p = layer_params(1000);
  p.set("sph_edge_ions", std::string("freeze"));
  const std::string msg = stop_message(p, 1.0504);
  std::printf("%s\n", msg.c_str());
  EXPECT_NE(msg.find("unstable step"), std::string::npos) << msg;
  EXPECT_NE(msg.find("the drift is implicit"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("kept within its limit"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cloud ion 1 from the layer's edge"), std::string::npos) << msg;
  EXPECT_NE(msg.find("edge treatment"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sph_jacobian_reuse = 1"), std::string::npos) << msg;
  p.set("sph_jacobian_reuse", 1.0);
  sph::SphSolver fresh(p);
  fresh.advance_to(1.0504);
  EXPECT_EQ(fresh.diagnostics().get("escaped"), 0.0);  // frozen, none left
}

TEST(SphLayer, HardCaseFastDiffusionSplitsTheSuperStep) {
  // alpha0 = 10 and the ionisation coefficient C x 0.01: the drift is 100x faster against
  // the dynamics, a hydrodynamic step spans thousands of explicit drift limits, and RKL2 is
  // split into steps of at most 32 stages (a single super-step of 200+ stages sent a third
  // of the ions past the edge at N = 16000). The run must finish and keep its books.
  Params p = layer_params(1000);
  p.set("alpha0", 10.0);
  p.set("ion_c", 7.5e-17);
  p.set("sph_timestep", std::string("rkl2"));
  sph::SphSolver s(p);
  const Diagnostics d0 = s.diagnostics();
  s.advance_to(0.3);
  const Diagnostics d = s.diagnostics();
  const double stages_per_step = d.get("rkl2_stages") / double(d.steps);
  std::printf("alpha0 = 10, C x 0.01, N = 1000: t~ = 0.3 in %ld steps, %.0f RKL2 stages a "
              "step, %g ions escaped\n", d.steps, stages_per_step, d.get("escaped"));
  EXPECT_GT(stages_per_step, 32.0);  // the split was needed
  EXPECT_LT(d.get("escaped"), 0.25 * 500);
  EXPECT_NEAR(d.get("flux_carried") + d.get("flux_escaped"),
              d0.get("flux_carried") + d0.get("flux_escaped"), 1e-12 * d0.get("flux_carried"));
}

TEST(SphLayer, TooLongRkl2StepIsRetriedFromItsStartingState) {
  // C x 1e-4 with alpha0 = 10 and C_cour = 2: the first RKL2 step loses more than a quarter
  // of the ions (StepTooLong) and is taken again from the saved state with half the step
  // (measured: 1 retry at N = 400). The books must be those of the kept steps alone.
  Params p = layer_params(400);
  p.set("alpha0", 10.0);
  p.set("ion_c", 7.5e-19);
  p.set("sph_timestep", std::string("rkl2"));
  p.set("sph_courant", 2.0);
  sph::SphSolver s(p);
  const Diagnostics d0 = s.diagnostics();
  s.advance_to(2.0);
  const Diagnostics d = s.diagnostics();
  EXPECT_GE(d.get("rejected_steps"), 1.0);
  EXPECT_EQ(long(s.bared_events().size()), s.escaped());  // each escaped ion one bared event
  EXPECT_LT(d.get("escaped"), 0.25 * 200);
  EXPECT_NEAR(d.get("flux_carried") + d.get("flux_escaped"),
              d0.get("flux_carried") + d0.get("flux_escaped"), 1e-12 * d0.get("flux_carried"));
}

TEST(SphLayer, HardCaseAlpha4) {
  // to 5.65e4 yr (t~ = 1.66 for alpha0 = 4): measured, the layer collapses from its edge and
  // the run stops with the time-step guard naming the cause (docs/sph.md)
  Params p = layer_params(400);
  p.set("alpha0", 4.0);
  const double t_end = 5.65e4 * si::yr / p.tilde_units().time;
  run_hard_case(p, t_end, "alpha0 = 4");
}

TEST(SphLayer, HardCaseWithoutTheDiffusionLimitIsDetectedAsUnstable) {
  // Issue 7: eq. (27) without the ion Alfven term and without the explicit diffusion limit
  // (sph_timestep=courant) steps the drift past h^2/2D; the run must stop naming the cause
  // instead of writing garbage. Measured: N = 1000 stops at step 12 (t~ = 0.022).
  Params p = layer_params(1000);
  p.set("sph_timestep", std::string("courant"));
  sph::SphSolver s(p);
  try {
    s.advance_to(1.0);
    FAIL() << "expected the instability to be detected";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    std::printf("courant mode, N = 1000: %s\n", msg.c_str());
    EXPECT_NE(msg.find("unstable step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("explicit limit h^2/2D"), std::string::npos) << msg;
    EXPECT_LT(s.steps(), 100);
  }
  // the same case with the limit (sph_timestep=diffusion) runs on, no alarm
  p.set("sph_timestep", std::string("diffusion"));
  sph::SphSolver ok(p);
  ok.advance_to(0.05);
  EXPECT_TRUE(std::isfinite(ok.diagnostics().get("B_c")));
}

TEST(SphLayer, ResultIndependentOfTheThreadCount) {
  // Issue 7: OpenMP on the particle loops, the result independent of the thread count.
  if (!sph::have_openmp()) GTEST_SKIP() << "built without OpenMP (ADL_OPENMP=OFF)";
  // small and short: with the suite's other tests on the same 2 cores, extra threads wait
  Params p = layer_params(400);
  std::vector<Profile> out;
  for (int threads : {1, 2}) {
    p.set("sph_threads", double(threads));
    sph::SphSolver s(p);
    s.advance_to(0.03);
    out.push_back(s.profile());
  }
  sph::set_particle_threads(1);
  for (size_t k = 1; k < out.size(); ++k) {
    ASSERT_EQ(out[k].z.size(), out[0].z.size());
    for (size_t j = 0; j < out[0].z.size(); ++j) {
      ASSERT_EQ(out[k].z[j], out[0].z[j]) << k << " " << j;  // bit-identical
      ASSERT_EQ(out[k].B[j], out[0].B[j]) << k << " " << j;
      ASSERT_EQ(out[k].rho[j], out[0].rho[j]) << k << " " << j;
    }
  }
}
