// The 1D limit of the 2D layer (issue 18, validation 1): with no perturbation the 2D run's
// B(z) at t~ = 1 is within the 1D SPH's own error at the same z resolution, both measured
// against the converged quasi-static fd solution (docs/layer2d.md, "The 1D limit").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/core/params.hpp"
#include "solver/fd/fd_solver.hpp"
#include "solver/sph/sph_solver.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace {
using namespace adl;

constexpr double kTime = 1.0;     // t~
constexpr double kWindow = 2.0;   // |z| < 2 z_inf: inside the 2D layer's cut at 3 z_inf
// The 1D runs at N and 2N bracket the 2D layer's mid-plane spacing; the 2D error is below
// the coarser one's and at most kFineRatio times the finer one's (measured: 2D 0.0133,
// 1D N = 64: 0.069, N = 128: 0.0114, ratio 1.17).
constexpr double kFineRatio = 1.5;

struct Reference {
  std::vector<double> z, B;
  double at(double zq) const {
    zq = std::abs(zq);
    const auto it = std::lower_bound(z.begin(), z.end(), zq);
    if (it == z.begin()) return B.front();
    if (it == z.end()) return B.back();
    const size_t k = size_t(it - z.begin());
    const double w = (zq - z[k - 1]) / (z[k] - z[k - 1]);
    return (1 - w) * B[k - 1] + w * B[k];
  }
};

double rms_error(const std::vector<double>& z, const std::vector<double>& B,
                 const std::vector<bool>& use, const Reference& ref, double z_max) {
  double sum = 0;
  long n = 0;
  for (size_t a = 0; a < z.size(); ++a) {
    if (!use[a] || std::abs(z[a]) > z_max) continue;
    const double d = B[a] - ref.at(z[a]);
    sum += d * d;
    ++n;
  }
  return n ? std::sqrt(sum / double(n)) : INFINITY;
}

TEST(Sph2dLimit, FieldAtUnitTimeIsWithinTheOneDimensionalSphErrorAtTheSameResolution) {
  Params p;
  p.set("sph2d_particles", 4096.0);
  FdSolver fd(FdConfig::from(p));
  fd.advance_to(kTime);
  const Profile pf = fd.profile();
  const Reference ref{pf.z, pf.B};

  sph2d::Sph2dSolver layer(p);
  const double z_inf = layer.config().z_inf;
  // the 2D lattice's row spacing at the mid-plane, (m / rho)^(1/2)
  double rho_c = 0;
  for (size_t a = 0; a < layer.neutrals().size(); ++a) rho_c = std::max(rho_c, layer.neutrals().rho[a]);
  const double spacing_2d = std::sqrt(layer.neutrals().m[0] / rho_c);
  layer.advance_to(kTime);
  const auto& ions2 = layer.ions();
  const double err_2d = rms_error(ions2.z, ions2.B, std::vector<bool>(ions2.size(), true), ref,
                                  kWindow * z_inf);

  // the 1D SPH runs whose mid-plane spacings bracket the 2D's: N and 2N
  struct OneD {
    long n = 0;
    double spacing = 0, err = 0;
  };
  auto run_1d = [&](long n) {
    Params q = p;
    q.set("sph_particles", double(n));
    sph::SphSolver s(q);
    std::vector<double> z = s.neutral_table().z;  // z~
    std::sort(z.begin(), z.end());
    const size_t up = size_t(std::upper_bound(z.begin(), z.end(), 0.0) - z.begin());
    OneD r;
    r.n = n;
    r.spacing = z[up] - z[up - 1];  // the gap across the mid-plane
    s.advance_to(kTime);
    const sph::ParticleTable ions1 = s.ion_table();  // tilde units
    std::vector<bool> cloud(ions1.z.size());
    for (size_t a = 0; a < cloud.size(); ++a) cloud[a] = ions1.flag[a] == 0;
    r.err = rms_error(ions1.z, ions1.B, cloud, ref, kWindow * z_inf);
    return r;
  };
  OneD coarse, fine = run_1d(2048);
  for (long n = 1024; n >= 64; n /= 2) {
    coarse = run_1d(n);
    if (coarse.spacing >= spacing_2d) break;
    fine = coarse;
  }
  std::printf("B at t~ = %.1f, rms against fd over |z| < %.0f z_inf: 2D (N = 4096, mid-plane "
              "spacing %.3f z~) %.4f; 1D SPH N = %ld (spacing %.3f z~) %.4f, N = %ld (%.3f z~) "
              "%.4f\n", kTime, kWindow, spacing_2d, err_2d, coarse.n, coarse.spacing, coarse.err,
              fine.n, fine.spacing, fine.err);
  ASSERT_GE(coarse.spacing, spacing_2d);
  ASSERT_LT(fine.spacing, spacing_2d);
  EXPECT_LT(err_2d, coarse.err);
  EXPECT_LT(err_2d, kFineRatio * fine.err);
  for (int m = 1; m <= 4; ++m)  // x-uniform to round-off (the unstable modes' growth from 1e-16)
    EXPECT_LT(layer.mode_amplitude(m, sph2d::Parity::Even), 1e-10) << "mode " << m;
}

}  // namespace
