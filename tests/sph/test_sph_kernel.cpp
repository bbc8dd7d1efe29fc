// M4 kernel, density summation, smoothing-length iteration, neighbour search, Neville,
// boundary extrapolation and the classification of bared / envelope ions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "solver/sph/boundaries.hpp"
#include "solver/sph/density.hpp"
#include "solver/sph/particles.hpp"
#include "solver/sph/ions.hpp"
#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"

using namespace adl::sph;
using adl::lagrange4;
using adl::neville;

namespace {
constexpr double kQuadratureTol = 1e-10;  // midpoint rule with 2e5 points on a C^2 kernel
constexpr double kUniformDensityTol = 1e-6;
constexpr double kDerivativeTol = 1e-6;   // central difference with step 1e-5 h
}  // namespace

TEST(Kernel, NormalisedToOneIn1D) {
  for (double h : {0.1, 1.0, 3.7}) {
    const int n = 200000;
    const double a = -2.0 * h, dz = 4.0 * h / n;
    double sum = 0.0, first_moment = 0.0;
    for (int k = 0; k < n; ++k) {
      const double z = a + (k + 0.5) * dz;
      sum += kernel(z, h) * dz;
      first_moment += z * kernel(z, h) * dz;
    }
    EXPECT_NEAR(sum, 1.0, kQuadratureTol) << "h = " << h;
    EXPECT_NEAR(first_moment, 0.0, kQuadratureTol);
  }
  EXPECT_EQ(kernel(2.0, 1.0), 0.0);
  EXPECT_NEAR(kernel(0.0, 1.0), 2.0 / 3.0, 1e-15);
}

TEST(Kernel, GradientAndDhMatchFiniteDifferences) {
  const double h = 0.8, eps = 1e-5 * h;
  for (double z = -1.9 * h; z < 1.9 * h; z += 0.137 * h) {
    const double fd = (kernel(z + eps, h) - kernel(z - eps, h)) / (2 * eps);
    EXPECT_NEAR(kernel_gradient(z, h), fd, kDerivativeTol) << "z = " << z;
    const double fdh = (kernel(z, h + eps) - kernel(z, h - eps)) / (2 * eps);
    EXPECT_NEAR(kernel_dh(z, h), fdh, kDerivativeTol) << "z = " << z;
  }
  // Hernquist & Katz: symmetric in the pair, antisymmetric gradient
  EXPECT_DOUBLE_EQ(kernel_sym(0.3, 0.5, 0.7), kernel_sym(-0.3, 0.7, 0.5));
  EXPECT_DOUBLE_EQ(kernel_gradient_sym(0.3, 0.5, 0.7), -kernel_gradient_sym(-0.3, 0.5, 0.7));
}

TEST(Density, UniformLineTo1e6) {
  // The M4 kernel is the cubic B-spline: with h an integer multiple of the spacing its lattice
  // sum is a partition of unity, so summation reproduces a uniform density to round-off.
  const int n = 400;
  const double rho0 = 2.5, dx = 0.01, m = rho0 * dx;
  std::vector<double> z(n), mass(n, m), rho;
  for (int k = 0; k < n; ++k) z[k] = (k - n / 2) * dx;
  for (double h_over_dx : {1.0, 2.0, 3.0}) {
    std::vector<double> h(n, h_over_dx * dx);
    density_at(z, h, z, mass, rho);
    for (int k = 40; k < n - 40; ++k)
      EXPECT_NEAR(rho[k] / rho0, 1.0, kUniformDensityTol) << "h/dx = " << h_over_dx << " k " << k;
  }
  // The adaptive h = 1.2 m / rho (non-integer h/dx) carries the lattice error of the kernel,
  // about 2e-3 for M4 (measured here so a change of kernel or eta shows up).
  std::vector<double> h(n, 1.7 * dx);
  const SmoothingIteration it = density_and_smoothing_length(z, mass, h, rho, 1.2, 1e-10);
  EXPECT_TRUE(it.converged);
  for (int k = 40; k < n - 40; ++k) {
    EXPECT_NEAR(rho[k] / rho0, 1.0, 2.5e-3) << k;
    EXPECT_NEAR(h[k], 1.2 * m / rho[k], 1e-9 * h[k]);
  }
}

TEST(Density, SmoothingLengthIterationConvergesOnAnUnevenLine) {
  // sech^2 layer (strongly varying spacing) from a poor first guess
  const int n = 300;
  std::vector<double> z(n), mass(n, 2.0 / n), h(n, 0.05), rho;
  for (int k = 0; k < n; ++k) z[k] = std::atanh(-1.0 + (k + 0.5) * 2.0 / n);
  const SmoothingIteration it = density_and_smoothing_length(z, mass, h, rho, 1.2, 1e-10);
  ASSERT_TRUE(it.converged) << "max relative change " << it.max_rel_change;
  EXPECT_LT(it.iterations, 40);
  for (int k = 0; k < n; ++k) {
    double sum = 0.0;  // the fixed point: rho(h) = sum m W(h) and h = eta m / rho, both to
    // the iteration's tolerance 1e-10 (a last Newton step from within 1e-3 linearises rho)
    for (int b = 0; b < n; ++b) sum += mass[b] * kernel(z[k] - z[b], h[k]);
    EXPECT_NEAR(sum / rho[k], 1.0, 1e-10);
    EXPECT_NEAR(h[k] * rho[k] / (1.2 * mass[k]), 1.0, 1e-8);
  }
  // interior density follows sech^2 (the layer of eq. 20) to the smoothing error
  EXPECT_NEAR(rho[n / 2] / 1.0, 1.0, 1e-2);
}

TEST(Neighbours, PairsMatchBruteForceAndSortRestoresOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 300;
  std::vector<double> z(n), h(n);
  for (int k = 0; k < n; ++k) z[k] = u(rng), h[k] = 0.005 + 0.02 * u(rng);
  std::vector<size_t> perm;
  ASSERT_TRUE(sorting_permutation(z, perm));
  std::vector<double> zs(n), hs(n);
  for (int k = 0; k < n; ++k) zs[k] = z[perm[k]], hs[k] = h[perm[k]];
  for (int k = 1; k < n; ++k) ASSERT_LE(zs[k - 1], zs[k]);
  std::vector<int> count(size_t(n) * n, 0);
  for_each_pair(zs, hs, [&](size_t i, size_t j, double) { ++count[i * n + j]; });
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const bool inside = std::abs(zs[i] - zs[j]) < 2.0 * std::max(hs[i], hs[j]);
      EXPECT_EQ(count[size_t(i) * n + j], inside ? 1 : 0) << i << " " << j;
    }
  const auto [lo, hi] = range_within(zs, 0.5, 0.1);
  for (size_t k = 0; k < size_t(n); ++k)
    EXPECT_EQ(k >= lo && k < hi, std::abs(zs[k] - 0.5) < 0.1) << k;
}

TEST(Neighbours, SortedWalkerAgreesWithBinarySearchInAnyQueryOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> z(300);
  for (double& v : z) v = u(rng);
  std::sort(z.begin(), z.end());
  z[100] = z[101];  // a tie
  std::vector<double> x(500), r(500);
  for (size_t k = 0; k < x.size(); ++k) x[k] = -0.1 + 1.2 * u(rng), r[k] = 0.05 * u(rng);
  x[7] = z[100];
  for (bool sorted : {false, true}) {
    if (sorted) std::sort(x.begin(), x.end());
    SortedWalker walk(z);
    for (size_t k = 0; k < x.size(); ++k) {
      EXPECT_EQ(walk.range_within(x[k], r[k]), range_within(z, x[k], r[k])) << k;
      EXPECT_EQ(walk.lower_bound(x[k]),
                size_t(std::lower_bound(z.begin(), z.end(), x[k]) - z.begin())) << k;
      EXPECT_EQ(walk.nearest(x[k]), nearest_index(z, x[k])) << k;
    }
  }
}

TEST(Neville, ReproducesPolynomialsAndInterpolatesNearest) {
  const double x[4] = {0.0, 0.4, 1.1, 2.0};
  double y[4];
  for (int k = 0; k < 4; ++k) y[k] = 1.0 - 2.0 * x[k] + 0.5 * x[k] * x[k] * x[k];
  for (double q : {-0.3, 0.2, 0.77, 1.5, 2.4})
    EXPECT_NEAR(neville(x, y, 4, q), 1.0 - 2.0 * q + 0.5 * q * q * q, 1e-12) << q;
  // lagrange4 (the 4-point path of interpolate_from_nearest) is the same cubic
  constexpr double kSameCubicTol = 1e-12;  // relative to max |y|
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    double xs[4], ys[4], ymax = 0.0;
    xs[0] = u(rng);
    for (int k = 1; k < 4; ++k) xs[k] = xs[k - 1] + 0.05 + u(rng);
    for (int k = 0; k < 4; ++k) ys[k] = 2.0 * u(rng) - 1.0, ymax = std::max(ymax, std::abs(ys[k]));
    const double q = xs[0] - 0.5 + (xs[3] - xs[0] + 1.0) * u(rng);
    EXPECT_NEAR(lagrange4(xs, ys, q), neville(xs, ys, 4, q), kSameCubicTol * ymax) << trial;
  }
  for (double q : {-0.3, 0.2, 0.77, 1.5, 2.4})
    EXPECT_NEAR(lagrange4(x, y, q), 1.0 - 2.0 * q + 0.5 * q * q * q, 1e-12) << q;
  std::vector<double> zi{0, 1, 2, 3, 4, 5, 6}, fi, xq{2.5, 0.2, 5.9}, out;
  for (double v : zi) fi.push_back(std::sin(v));
  interpolate_from_nearest(xq, zi, fi, 4, out);
  // cubic error bound max|f''''|/4! prod|x - x_i| <= 0.03 for these windows
  for (size_t k = 0; k < xq.size(); ++k) EXPECT_NEAR(out[k], std::sin(xq[k]), 3e-2);
}

TEST(Boundaries, LinearExtrapolationFromTheOutermostCloudParticles) {
  const std::uint8_t C = std::uint8_t(Flag::Cloud), Bd = std::uint8_t(Flag::Boundary);
  std::vector<double> z{-3, -2, -1, 0, 1, 2, 3};
  std::vector<std::uint8_t> flag{Bd, C, C, C, C, C, Bd};
  std::vector<double> f{99, -3, -1, 1, 3, 5, 99};  // 2 z + 1 on the cloud
  ASSERT_TRUE(extrapolate_from_cloud(z, flag, f));
  EXPECT_DOUBLE_EQ(f.front(), -5.0);
  EXPECT_DOUBLE_EQ(f.back(), 7.0);
}

TEST(Boundaries, BaredAndEnvelopeIons) {
  const std::uint8_t C = std::uint8_t(Flag::Cloud), Bd = std::uint8_t(Flag::Boundary);
  std::vector<double> zn{-2, -1, 0, 1, 2, 3};  // last neutral is a boundary neutral
  std::vector<std::uint8_t> fn{C, C, C, C, C, Bd};
  std::vector<double> zi{-1.5, 0.5, 2.5, 9.0}, hc(4, 0.6);
  std::vector<std::uint8_t> fi{C, C, C, C};
  const EdgeEvents ev = classify_edge_ions(zi, hc, zn, fn, /*escape_beyond_edge=*/false, fi);
  ASSERT_EQ(ev.bared.size(), 1u);       // z = 9: no neutral within 1.2
  EXPECT_EQ(ev.bared[0], 3u);
  EXPECT_EQ(ev.envelope, 1);            // z = 2.5: beyond the outermost cloud neutral
  EXPECT_EQ(fi[0], C);
  EXPECT_EQ(fi[1], C);
  EXPECT_EQ(fi[2], std::uint8_t(Flag::Envelope));
  EXPECT_EQ(fi[3], std::uint8_t(Flag::Bared));
}

TEST(Boundaries, IonsBeyondTheNeutralEdgeEscapeWhenAsked) {
  const std::uint8_t C = std::uint8_t(Flag::Cloud), Bd = std::uint8_t(Flag::Boundary);
  std::vector<double> zn{-2, -1, 0, 1, 2, 3};
  std::vector<std::uint8_t> fn{C, C, C, C, C, Bd};
  std::vector<double> zi{-1.5, 0.5, 2.5, 9.0}, hc(4, 0.6);
  std::vector<std::uint8_t> fi{C, C, C, C};
  const EdgeEvents ev = classify_edge_ions(zi, hc, zn, fn, /*escape_beyond_edge=*/true, fi);
  ASSERT_EQ(ev.bared.size(), 2u);  // z = 2.5 (beyond the edge) and z = 9 (no neutral)
  EXPECT_EQ(ev.bared[0], 2u);
  EXPECT_EQ(ev.bared[1], 3u);
  EXPECT_EQ(ev.envelope, 0);
  EXPECT_EQ(fi[1], C);
  EXPECT_EQ(fi[2], std::uint8_t(Flag::Bared));
}
