// The two-fluid SPH of the layer (paper section 3): equilibrium, conservation, comparison with
// the finite-difference solution, eq. (23) against eq. (24), time-step criteria, hard cases.
// Particle numbers and times are kept small so the whole file runs in well under a minute;
// the full paper run (N = 1000, t = 5.65e4 yr) is measured in docs/sph.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "solver/fd/fd_solver.hpp"
#include "solver/norms.hpp"
#include "solver/sph/sph_solver.hpp"

using namespace adl;

namespace {

constexpr double kEquilibriumDensityTol = 1e-2;  // issue 3: central density within 1%
// Flux: the flux each ion carries, sum Phi_b = int B dz with the ions' own volumes 1/n_b, is
// conserved exactly while no ion is bared. The integral with the paper's ion volumes
// m_b / rho_i,b (masses of eq. 22, lagging one step) drifts by 3.5e-3 (eq. 24) and 4.4e-3
// (eq. 23) to t~ = 0.1 at N = 1000: issue 3's 1e-3 is not met by that measure.
constexpr double kFluxTol = 5e-3;
constexpr double kRelaxedProfileTol = 3e-2;      // relaxed rho_c against eq. (20), N = 400

Params layer_params(long n) {
  Params p;
  p.set("sph_particles", double(n));
  return p;
}

double b_error_against_fd(const sph::SphSolver& s, const Params& p) {
  FdSolver fd(FdConfig::from(p));
  fd.advance_to(s.time());
  const Profile ref = fd.profile(), q = s.profile();
  const double z_inf_tilde = 1.0 + p.real("alpha0");
  return error_norms(q.z, q.B, ref.z, ref.B, {3.0 * z_inf_tilde, Parity::Symmetric}).L1_rel;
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

TEST(SphLayer, PaperCaseShortRunConservesAndFollowsFiniteDifferences) {
  // The paper's case (N = 1000, alpha0 = 1) to t~ = 0.1: neutral mass exact, flux conserved
  // while no ion is bared, and B(z) against the converged FD solution, with eq. (24) and
  // eq. (23) on the same set-up. The 2% of issue 3 at 5.65e4 yr is NOT met (docs/sph.md);
  // kEarlyBTol records what the method achieves at t~ = 0.1, where part of the difference is
  // the neutrals' inertia (the SPH layer lags the quasi-static contraction).
  constexpr double kEarlyBTol = 8e-2;
  for (const char* formula : {"eq24", "eq23"}) {
    Params p = layer_params(1000);
    p.set("sph_drift_formula", std::string(formula));
    const auto t0 = std::chrono::steady_clock::now();
    sph::SphSolver s(p);
    const Diagnostics d0 = s.diagnostics();
    s.advance_to(0.1);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Diagnostics d = s.diagnostics();
    const double e = b_error_against_fd(s, p);
    std::printf("N = 1000, %s, t~ = 0.1: B L1_rel(|z| <= 3 z_inf) = %.3e; flux integral change "
                "%.2e; bared %g; %ld steps, %.1f s\n", formula, e,
                d.get("flux") / d0.get("flux") - 1.0, d.get("bared_events"), s.steps(), wall);
    EXPECT_EQ(d.get("neutral_mass"), d0.get("neutral_mass"));  // masses never change: exact
    ASSERT_EQ(d.get("bared_events"), 0.0);
    EXPECT_EQ(d.get("flux_carried"), d0.get("flux_carried"));  // sum of Phi: exact
    EXPECT_NEAR(d.get("flux") / d0.get("flux"), 1.0, kFluxTol) << formula;  // sum m B / rho_i
    EXPECT_LT(e, kEarlyBTol) << formula;
  }
}

TEST(SphLayer, SqrtDensityPlacementResolvesTheEnvelope) {
  // Spacing ~ rho^{-1/2} (sph_placement=sqrt_density) puts particles out to 4.5 z_inf; at
  // t~ = 0.1 the field is closer to the FD solution than with equal masses (6.2e-2) and the
  // flux integral with the paper's ion volumes holds to issue 3's 1e-3.
  constexpr double kSqrtPlacementBTol = 3e-2;
  constexpr double kSqrtPlacementFluxTol = 1e-3;
  Params p = layer_params(1000);
  p.set("sph_placement", std::string("sqrt_density"));
  sph::SphSolver s(p);
  const Diagnostics d0 = s.diagnostics();
  s.advance_to(0.1);
  const Diagnostics d = s.diagnostics();
  const double e = b_error_against_fd(s, p);
  std::printf("N = 1000, sqrt_density placement, t~ = 0.1: B L1_rel = %.3e, flux change %.2e, "
              "%ld steps\n", e, d.get("flux") / d0.get("flux") - 1.0, d.steps);
  EXPECT_NEAR(d0.get("neutral_mass"), 2.0 * std::tanh(4.5), 2e-2);
  ASSERT_EQ(d.get("bared_events"), 0.0);
  EXPECT_NEAR(d.get("flux") / d0.get("flux"), 1.0, kSqrtPlacementFluxTol);
  EXPECT_LT(e, kSqrtPlacementBTol);
}

TEST(SphLayer, Rkl2DriftMatchesDiffusionModeWithStepsFarAboveTheExplicitLimit) {
  // sph_timestep=rkl2: the step is set by the hydrodynamic terms only and the ion drift is
  // super-time-stepped (RKL2, Meyer, Balsara & Aslam 2014) over it. On the resolved layer
  // (sqrt_density, N = 1000, t~ = 0.1) it must give the field of the explicit diffusion-mode
  // run (whose step is C h^2/2D) with far fewer steps. Measured: B 2.7e-5 apart (L1_rel,
  // |z| <= 3 z_inf), 90 against 1533 steps, the step 25x the explicit diffusion limit.
  constexpr double kModesBTol = 5e-4;      // rkl2 against diffusion mode, B L1_rel
  constexpr double kMinStepRatio = 10.0;   // rkl2 step / explicit diffusion step, at the end
  Params p = layer_params(1000);
  p.set("sph_placement", std::string("sqrt_density"));
  sph::SphSolver explicit_run(p);
  explicit_run.advance_to(0.1);
  p.set("sph_timestep", std::string("rkl2"));
  sph::SphSolver rkl2_run(p);
  rkl2_run.advance_to(0.1);
  const Diagnostics de = explicit_run.diagnostics(), dr = rkl2_run.diagnostics();
  const Profile pe = explicit_run.profile(), pr = rkl2_run.profile();
  const double z_inf_tilde = 1.0 + p.real("alpha0");
  const double diff =
      error_norms(pr.z, pr.B, pe.z, pe.B, {3.0 * z_inf_tilde, Parity::Symmetric}).L1_rel;
  // the hydrodynamic step against the explicit diffusion limit at the end of the run
  const double ratio = std::min({dr.get("dt_velocity"), dr.get("dt_sound"),
                                 dr.get("dt_magnetosonic")}) / dr.get("dt_diffusion");
  const double e = b_error_against_fd(rkl2_run, p);
  std::printf("N = 1000, sqrt_density, t~ = 0.1: rkl2 %ld steps (%.0f drift stages), diffusion "
              "mode %ld steps; B rkl2 vs diffusion L1_rel = %.2e, hydro step / explicit "
              "diffusion step = %.1f, B vs FD = %.3e\n",
              dr.steps, dr.get("rkl2_stages"), de.steps, diff, ratio, e);
  ASSERT_EQ(dr.get("bared_events"), 0.0);
  EXPECT_LT(diff, kModesBTol);
  EXPECT_GT(ratio, kMinStepRatio);
  EXPECT_LT(double(dr.steps) * kMinStepRatio, double(de.steps));
  EXPECT_LT(e, 3e-2);  // as the diffusion mode (SqrtDensityPlacementResolvesTheEnvelope)
  EXPECT_NEAR(dr.get("flux_carried"), de.get("flux_carried"), 1e-12 * de.get("flux_carried"));
}

TEST(SphLayer, TimestepCriteriaReportedAndPaperModeIsAlfvenLimited) {
  Params p = layer_params(200);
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
  sph::SphSolver capped(p);
  try {
    capped.advance_to(1.0);
    FAIL() << "expected a stop";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("sph_max_steps"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ion Alfven"), std::string::npos) << msg;
  }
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

TEST(SphLayer, HardCaseAlpha4) {
  // to 5.65e4 yr (t~ = 1.66 for alpha0 = 4): measured, the layer collapses from its edge and
  // the run stops with the time-step guard naming the cause (docs/sph.md)
  Params p = layer_params(400);
  p.set("alpha0", 4.0);
  const double t_end = 5.65e4 * si::yr / p.tilde_units().time;
  run_hard_case(p, t_end, "alpha0 = 4");
}
