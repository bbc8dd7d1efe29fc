// The error-norm module (solver/norms.*): definitions on known functions, parity, window.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "solver/core/norms.hpp"

using namespace adl;

namespace {
std::vector<double> linspace(double a, double b, size_t n) {
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = a + (b - a) * double(i) / double(n - 1);
  return x;
}
}  // namespace

TEST(Norms, DiscreteDefinitionsOfSplashAndNdspmhd) {
  // Reference 2 everywhere, samples off by +0.1, -0.3, +0.2: N = 3, max|ref| = 2.
  const std::vector<double> z_ref{-10, 10}, f_ref{2, 2};
  const std::vector<double> z{-1, 0, 1}, f{2.1, 1.7, 2.2};
  const ErrorNorms n = error_norms(z, f, z_ref, f_ref);
  EXPECT_EQ(n.count, 3u);
  EXPECT_NEAR(n.L1, (0.1 + 0.3 + 0.2) / (3 * 2.0), 1e-14);
  EXPECT_NEAR(n.L2, std::sqrt((0.01 + 0.09 + 0.04) / 3) / 2.0, 1e-14);
  EXPECT_NEAR(n.Linf, 0.3 / 2.0, 1e-14);
  EXPECT_DOUBLE_EQ(norm_value(n, "L1"), n.L1);
  EXPECT_DOUBLE_EQ(norm_value(n, "Linf"), n.Linf);
  EXPECT_THROW(norm_value(n, "L3"), std::invalid_argument);
}

TEST(Norms, RelativeIntegralFormOfAKnownFunction) {
  // f = (1 + d) cos z against cos z on |z| <= pi/2: L1_rel = L2_rel = d (up to the rule).
  const double d = 1e-3;
  const auto z = linspace(-M_PI / 2, M_PI / 2, 2001);
  std::vector<double> f(z.size()), r(z.size());
  for (size_t i = 0; i < z.size(); ++i) r[i] = std::cos(z[i]), f[i] = (1 + d) * r[i];
  const ErrorNorms n = error_norms(z, f, z, r);
  EXPECT_NEAR(n.L1_rel, d, 1e-12);
  EXPECT_NEAR(n.L2_rel, d, 1e-12);
  // A shift in z: int |sin(z) eps| / int cos = 2 eps / 2 to first order in eps.
  std::vector<double> g(z.size());
  const double eps = 1e-4;
  for (size_t i = 0; i < z.size(); ++i) g[i] = std::cos(z[i] + eps);
  EXPECT_NEAR(error_norms(z, g, z, r).L1_rel, eps, 1e-6);
}

TEST(Norms, InterpolatesTheReferenceToSecondOrder) {
  // Reference sampled coarsely, samples exact: the error is the interpolation error ~ h^2.
  auto error_for = [](size_t n_ref) {
    const auto z_ref = linspace(0, 3, n_ref);
    std::vector<double> f_ref(n_ref);
    for (size_t i = 0; i < n_ref; ++i) f_ref[i] = std::exp(-z_ref[i] * z_ref[i]);
    const auto z = linspace(0, 3, 777);
    std::vector<double> f(z.size());
    for (size_t i = 0; i < z.size(); ++i) f[i] = std::exp(-z[i] * z[i]);
    return error_norms(z, f, z_ref, f_ref).L1_rel;
  };
  const double e1 = error_for(41), e2 = error_for(81);
  EXPECT_GT(e1, 0.0);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.2);
}

TEST(Norms, MirrorsAHalfReferenceWithTheFieldsParity) {
  // Half reference z >= 0; samples on both sides.
  const auto z_ref = linspace(0, 5, 501);
  std::vector<double> even(z_ref.size()), odd(z_ref.size());
  for (size_t i = 0; i < z_ref.size(); ++i) even[i] = 1.0 / std::cosh(z_ref[i]), odd[i] = std::tanh(z_ref[i]);
  const auto z = linspace(-4, 4, 161);
  std::vector<double> f_even(z.size()), f_odd(z.size());
  for (size_t i = 0; i < z.size(); ++i) f_even[i] = 1.0 / std::cosh(z[i]), f_odd[i] = std::tanh(z[i]);
  EXPECT_LT(error_norms(z, f_even, z_ref, even, {5.0, Parity::Symmetric}).Linf, 1e-4);
  EXPECT_LT(error_norms(z, f_odd, z_ref, odd, {5.0, Parity::Antisymmetric}).Linf, 1e-4);
  // The wrong parity is caught: an odd field mirrored as even misses by 2 |f| for z < 0.
  EXPECT_GT(error_norms(z, f_odd, z_ref, odd, {5.0, Parity::Symmetric}).Linf, 1.0);
  EXPECT_EQ(field_parity("vd_tilde"), Parity::Antisymmetric);
  EXPECT_EQ(field_parity("v_tilde"), Parity::Antisymmetric);
  EXPECT_EQ(field_parity("v_m_s"), Parity::Antisymmetric);
  EXPECT_EQ(field_parity("B_tilde"), Parity::Symmetric);
  EXPECT_EQ(field_parity("rho_kg_m3"), Parity::Symmetric);
}

TEST(Norms, WindowSelectsSamplesByAbsoluteHeight) {
  const std::vector<double> z_ref{0, 10}, f_ref{1, 1};
  const std::vector<double> z{-3, -1, 0.5, 2, 4}, f{9, 1, 1, 1, 9};  // errors only at |z| > 2.5
  const ErrorNorms inside = error_norms(z, f, z_ref, f_ref, {2.5, Parity::Symmetric});
  EXPECT_EQ(inside.count, 3u);
  EXPECT_EQ(inside.Linf, 0.0);
  const ErrorNorms all = error_norms(z, f, z_ref, f_ref);
  EXPECT_EQ(all.count, 5u);
  EXPECT_NEAR(all.Linf, 8.0, 1e-14);
  EXPECT_EQ(error_norms(z, f, z_ref, f_ref, {0.1, Parity::Symmetric}).count, 0u);
}
