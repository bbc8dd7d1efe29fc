// Every derived number in the tables of physics.md, recomputed from the SI constants.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/core/params.hpp"
#include "solver/physics/layer.hpp"
#include "solver/core/units.hpp"

using namespace adl;

namespace {
// physics.md quotes 3-4 significant figures; this is the tolerance of a quoted value.
constexpr double kQuoted = 2e-3;
void expect_quoted(double value, double quoted, double rel = kQuoted) {
  EXPECT_NEAR(value / quoted, 1.0, rel) << "value " << value << " vs quoted " << quoted;
}
const Params kPaper;
}  // namespace

TEST(CodeUnits, PaperUnitsDerivedFromLengthTimeAndG) {
  const CodeUnits c = CodeUnits::paper();
  expect_quoted(c.mass, 4.030e29);
  expect_quoted(c.density, 1.505e-11);
  expect_quoted(c.velocity, 948.1);
  expect_quoted(c.B, 4.12e-6, 3e-3);
  // G = 1 in code units by construction.
  EXPECT_NEAR(si::G * c.mass * c.time * c.time / std::pow(c.length, 3), 1.0, 1e-14);
}

TEST(TildeUnits, ShuUnitsOfThePaperCase) {
  const TildeUnits u = kPaper.tilde_units();
  expect_quoted(u.sigma_inf, 2.7013, 1e-4);
  expect_quoted(u.length, 7.945e13);
  expect_quoted(u.length / si::AU, 531.1);
  expect_quoted(u.z_inf / si::AU, 1062.2, 1e-4);
  EXPECT_NEAR(u.z_inf / u.length, 1.0 + kPaper.real("alpha0"), 1e-12);  // z_inf = (1+alpha0) units
  expect_quoted(u.density, 3.4e-14, 1e-2);
  expect_quoted(u.B, 87.70e-9);
  expect_quoted(u.B * std::sqrt(0.5), 62.0e-9);  // central B~ = sqrt(alpha0/(1+alpha0))
  expect_quoted(u.time, 1.6974e12, 1e-4);
  expect_quoted(u.time / si::yr, 5.379e4);
  expect_quoted(u.vd, 23.40);
  expect_quoted(u.eps_tilde, 1.877e-10);
  // The paper's SPH run to 56 [t] is t~ = 1.04.
  expect_quoted(56.0 * CodeUnits::paper().time / u.time, 1.04, 5e-3);
}

TEST(DerivedFacts, CostTableOfPhysicsMd) {
  const LayerCase c = kPaper.layer_case();
  const TildeUnits u = kPaper.tilde_units();
  const double rho_i = layer::ion_density(c.rho0, c.ion_c, c.ion_c_prime);
  expect_quoted(rho_i, 9.78e-22);
  const double x_i = (rho_i / kPaper.real("mu_ion")) / (c.rho0 / kPaper.real("mu_neutral"));
  expect_quoted(x_i, 4.4e-9, 1e-2);
  const double B_c = u.B * std::sqrt(c.alpha0 / (1.0 + c.alpha0));
  expect_quoted(B_c / std::sqrt(si::mu0 * rho_i), 1.77e6);
  expect_quoted(B_c / std::sqrt(si::mu0 * c.rho0), 424.0);
  const double D = B_c * B_c / (si::mu0 * c.gamma_ad * rho_i * c.rho0);
  expect_quoted(D, 5.26e15);
  // 500 equal-mass neutral particles between +-4.5 z_inf; smoothing length h = 1.2 spacing.
  const double spacing = 2.0 * u.sigma_inf * std::tanh(4.5) / 500.0 / c.rho0;
  expect_quoted(spacing / si::AU, 4.25);
  const double h = 1.2 * spacing, C_cour = 0.8;
  const double v_alfven_ion = B_c / std::sqrt(si::mu0 * rho_i);
  EXPECT_NEAR(u.time / (C_cour * h / v_alfven_ion) / 4.9e6, 1.0, 1e-2);
  EXPECT_NEAR(u.time / (h * h / (2.0 * D)) / 3.1e4, 1.0, 2e-2);
  EXPECT_NEAR(u.time / (C_cour * h / c.a) / 8.3e2, 1.0, 1e-2);
  // Ratio of the dynamical to the ambipolar time unit, about 0.16 (physics.md).
  EXPECT_NEAR(u.dyn_time / u.time, 0.16, 0.01);
}

TEST(TildeUnits, ConsistentWithEquation15) {
  // The tilde drift unit times the tilde field/density units closes eq. (19):
  // v_d = -(1/(gamma C rho^{1/2})) d(B^2/2mu0)/dsigma  <=>  v~ = -(1/rho~^{1/2}) dB~^2/dsigma~.
  const LayerCase c = kPaper.layer_case();
  const TildeUnits u = kPaper.tilde_units();
  const double lhs = u.vd;
  const double rhs = (u.B * u.B / (2.0 * si::mu0)) / u.sigma_inf /
                     (c.gamma_ad * c.ion_c * std::sqrt(u.density));
  EXPECT_NEAR(lhs / rhs, 1.0, 1e-12);
}
