// The slab self-gravity (solver/sph2d/slab_gravity): the mesh solve against the exact
// fields of the sech^2 sheet and of single-mode perturbations (closed form and Green's
// function quadrature), its convergence in dz, the particle-mesh path (field, momentum,
// mirror and translation symmetry, thread independence) and the refusal of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/sph2d/slab_gravity.hpp"

namespace {
using namespace adl::sph2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kFourPiG = 2.0;  // the tilde units: laplacian Phi = 2 rho

// Named tolerances (measured values in docs/layer2d.md, "Self-gravity").
// The mesh tests span |z| <= 4 z_inf (a particle layer's extent); nz = 256 is dz = z_inf / 32.
constexpr double kMeshHalfHeight = 4.0;         // in z_inf
constexpr double kMeshFieldTolerance = 1e-3;    // max error / max|g| at nz = 256
constexpr double kMinimumOrder = 1.8;           // log2 of the error ratio per doubling of nz
constexpr double kParticleFieldTolerance = 2e-3;  // lattice sheet vs -2 tanh(z), mesh 64 x 128
constexpr double kPointMassTolerance8Cells = 5e-3;  // pair force at 8 cells vs exact
constexpr double kMinimumOrderX = 3.5;          // the 4th-order x difference, per doubling of nx
constexpr double kRoundOff = 1e-12;             // relative: momentum, symmetries

double sheet_density(double z, double alpha0) {
  const double z_inf = 1.0 + alpha0, s = 1.0 / std::cosh(z / z_inf);
  return s * s / (1.0 + alpha0);
}

// A z-profile's field on the mesh: phi(z) cos(kx), gx = k phi sin(kx), gz = -phi'(z) cos(kx).
struct ModeField {
  std::function<double(double)> phi, dphi_dz;
};

// The mode's field from B(z) = int_{-Z}^z e^{-k(z - z')} rho dz' and A(z) = int_z^Z
// e^{-k(z' - z)} rho dz': Phi_k = -(four_pi_G / 2k) (B + A), dPhi_k/dz = (four_pi_G / 2) (B - A).
ModeField green_field(double k, std::function<double(double)> below, std::function<double(double)> above) {
  ModeField f;
  f.phi = [=](double z) { return -kFourPiG / (2 * k) * (below(z) + above(z)); };
  f.dphi_dz = [=](double z) { return kFourPiG / 2 * (below(z) - above(z)); };
  return f;
}

struct MeshErrors {
  double phi = 0, gx = 0, gz = 0;  // max error / max|reference| of each field
};

// Solves rho(z) cos(kx) (k = 2 pi mode / lx; mode 0: rho(z)) given at the cell centres and
// compares the mesh fields with the reference at every cell centre.
MeshErrors mesh_errors(int nx, int nz, double lx, int mode, double z_half,
                       const std::function<double(double)>& rho, const ModeField& ref) {
  SlabGravityConfig cfg;
  cfg.lx = lx;
  cfg.nx = nx;
  cfg.nz = nz;
  cfg.four_pi_G = kFourPiG;
  SlabGravity gravity(cfg);
  SlabMeshGeometry geo;
  geo.lx = lx, geo.nx = nx, geo.nz = nz, geo.z_half = z_half;
  const double k = 2.0 * kPi * mode / lx;
  std::vector<double> cells(std::size_t(nx) * nz);
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i)
      cells[std::size_t(j) * nx + i] = rho(geo.z_centre(j)) * std::cos(k * geo.x_centre(i));
  gravity.accelerations_from_mesh_density(cells.data(), z_half, nullptr, nullptr, 0, nullptr, nullptr);
  EXPECT_DOUBLE_EQ(gravity.mesh().z_half, z_half);
  double err[3] = {0, 0, 0}, top[3] = {0, 0, 0};
  for (int j = 0; j < nz; ++j) {
    const double z = geo.z_centre(j), p = ref.phi(z), dp = ref.dphi_dz(z);
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = std::size_t(j) * nx + i;
      const double x = geo.x_centre(i);
      const double want[3] = {p * std::cos(k * x), k * p * std::sin(k * x), -dp * std::cos(k * x)};
      const double got[3] = {gravity.mesh_phi()[c], gravity.mesh_gx()[c], gravity.mesh_gz()[c]};
      for (int f = 0; f < 3; ++f) {
        err[f] = std::max(err[f], std::abs(got[f] - want[f]));
        top[f] = std::max(top[f], std::abs(want[f]));
      }
    }
  }
  MeshErrors e;
  e.phi = err[0] / top[0];
  e.gx = mode == 0 ? err[1] / top[2] : err[1] / top[1];  // mode 0: gx must vanish
  e.gz = err[2] / top[2];
  return e;
}

// Errors at nz = 64 .. 512; checks the tolerance at 256 and the order of each doubling.
void check_convergence(const char* name, const std::function<MeshErrors(int)>& errors_at) {
  std::vector<MeshErrors> e;
  for (int nz : {64, 128, 256, 512}) {
    e.push_back(errors_at(nz));
    std::printf("[ measured ] %s nz=%d: phi %.3e gx %.3e gz %.3e\n", name, nz, e.back().phi,
                e.back().gx, e.back().gz);
  }
  EXPECT_LE(e[2].gz, kMeshFieldTolerance) << name;
  EXPECT_LE(e[2].phi, kMeshFieldTolerance) << name;
  for (std::size_t r = 1; r < e.size(); ++r) {
    const double order_gz = std::log2(e[r - 1].gz / e[r].gz);
    const double order_phi = std::log2(e[r - 1].phi / e[r].phi);
    std::printf("[ measured ] %s order gz %.2f phi %.2f\n", name, order_gz, order_phi);
    EXPECT_GE(order_gz, kMinimumOrder) << name << " step " << r;
    EXPECT_GE(order_phi, kMinimumOrder) << name << " step " << r;
  }
}

// 1. The unperturbed sheet: g_z = -four_pi_G sigma(z), sigma = int_0^z rho0 = tanh(z/z_inf),
// Phi = four_pi_G z_inf ln cosh(z/z_inf) + C with C = (four_pi_G/2) int |z'| rho0 over the
// mesh, = four_pi_G z_inf (u tanh u - ln cosh u), u = Z/z_inf. The truncation at |z| = Z is
// symmetric, so the field inside is still exact.
TEST(SlabGravityMesh, SechSheetConvergesToTheSpitzerField) {
  for (double alpha0 : {0.0, 1.0}) {
    const double z_inf = 1.0 + alpha0, z_half = kMeshHalfHeight * z_inf, u = z_half / z_inf;
    const double constant = kFourPiG * z_inf * (u * std::tanh(u) - std::log(std::cosh(u)));
    ModeField ref;
    ref.phi = [=](double z) { return constant + kFourPiG * z_inf * std::log(std::cosh(z / z_inf)); };
    ref.dphi_dz = [=](double z) { return kFourPiG * std::tanh(z / z_inf); };
    const auto rho = [=](double z) { return sheet_density(z, alpha0); };
    const std::string name = "sheet alpha0=" + std::to_string(int(alpha0));
    check_convergence(name.c_str(), [&](int nz) {
      const MeshErrors e = mesh_errors(8, nz, 3.0, 0, z_half, rho, ref);
      EXPECT_LE(e.gx, kRoundOff) << "an x-independent density has no g_x";
      return e;
    });
  }
}

// 2a. alpha0 = 0, k = 2: the Green's function integral of sech^2 has a closed form. With
//   F(z) = int_{-inf}^z e^{2z'} sech^2 z' dz' = 2 [ln(1 + e^{2z}) - e^{2z} / (1 + e^{2z})]
// the density truncated at |z| = Z (as on the mesh) has
//   B(z) = e^{-2z} [F(z) - F(-Z)],  A(z) = e^{2z} [F(-z) - F(-Z)].
double sech2_f(double z) {
  const double u = std::exp(2.0 * z);
  return 2.0 * (std::log1p(u) - u / (1.0 + u));
}

ModeField closed_form_k2(double eps, double z_half) {
  return green_field(
      2.0, [=](double z) { return eps * std::exp(-2 * z) * (sech2_f(z) - sech2_f(-z_half)); },
      [=](double z) { return eps * std::exp(2 * z) * (sech2_f(-z) - sech2_f(-z_half)); });
}

TEST(SlabGravityMesh, PerturbationMatchesClosedFormAtK2) {
  const double k = 2.0, lx = 2.0 * kPi / k, eps = 0.1, z_half = kMeshHalfHeight;
  const ModeField ref = closed_form_k2(eps, z_half);
  const auto rho = [=](double z) { return eps * sheet_density(z, 0.0); };
  check_convergence("mode k=2 alpha0=0", [&](int nz) {
    const MeshErrors e = mesh_errors(64, nz, lx, 1, z_half, rho, ref);
    EXPECT_LE(e.gx, kMeshFieldTolerance);
    return e;
  });
}

// g_x converges at fourth order in dx (the x difference); nz = 1024 keeps the z error below.
TEST(SlabGravityMesh, PerturbationGxConvergesAtFourthOrderInX) {
  const double k = 2.0, lx = 2.0 * kPi / k, eps = 0.1, z_half = kMeshHalfHeight;
  const ModeField ref = closed_form_k2(eps, z_half);
  const auto rho = [=](double z) { return eps * sheet_density(z, 0.0); };
  std::vector<double> err;
  for (int nx : {8, 16, 32}) {
    err.push_back(mesh_errors(nx, 1024, lx, 1, z_half, rho, ref).gx);
    std::printf("[ measured ] mode k=2 gx, nx=%d per wavelength (nz=1024): %.3e\n", nx, err.back());
  }
  for (std::size_t r = 1; r < err.size(); ++r) EXPECT_GE(std::log2(err[r - 1] / err[r]), kMinimumOrderX);
}

// int_a^b f by composite 5-point Gauss-Legendre (Abramowitz & Stegun 25.4.30) on panels no
// wider than 0.05 (error ~ h^10: far below the mesh errors measured).
double quadrature(double a, double b, const std::function<double(double)>& f) {
  static const double node[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                 0.5384693101056831, 0.9061798459386640};
  static const double weight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                   0.4786286704993665, 0.2369268850561891};
  const int panels = std::max(1, int(std::ceil((b - a) / 0.05)));
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for (int q = 0; q < 5; ++q) sum += 0.5 * h * weight[q] * f(a + (p + 0.5 + 0.5 * node[q]) * h);
  return sum;
}

// 2b. alpha0 = 1, k z_inf = 1 (the Ledoux scale) on two wavelengths: the reference is the
// Green's function integral of the (truncated) density by quadrature, split at z.
TEST(SlabGravityMesh, PerturbationMatchesGreensFunctionQuadrature) {
  const double alpha0 = 1.0, z_inf = 1.0 + alpha0, k = 1.0 / z_inf, lx = 2 * (2 * kPi / k);
  const double z_half = kMeshHalfHeight * z_inf, eps = 0.1;
  const auto rho = [=](double z) { return eps * sheet_density(z, alpha0); };
  const auto below = [=](double z) {  // int_{-Z}^z e^{-k(z - z')} rho dz'
    return quadrature(-z_half, z, [&](double s) { return std::exp(-k * (z - s)) * rho(s); });
  };
  const auto above = [=](double z) {
    return quadrature(z, z_half, [&](double s) { return std::exp(-k * (s - z)) * rho(s); });
  };
  const ModeField ref = green_field(k, below, above);
  check_convergence("mode k z_inf=1 alpha0=1", [&](int nz) {
    const MeshErrors e = mesh_errors(128, nz, lx, 2, z_half, rho, ref);
    EXPECT_LE(e.gx, kMeshFieldTolerance);
    return e;
  });
}

// 3. Particles: nx_p columns of nz_p particles at the mass quantiles of the alpha0 = 0 sheet,
// z_b = atanh((2b + 1)/nz_p - 1), equal masses 2 lx / (nx_p nz_p) (column 1 on each side).
// The exact field at particle b of that set is -2 ((2b + 1)/nz_p - 1) = -2 tanh(z_b).
struct Particles {
  std::vector<double> x, z, m;
  std::size_t size() const { return x.size(); }
};

Particles sheet_lattice(int nx_p, int nz_p, double lx) {
  Particles p;
  for (int a = 0; a < nx_p; ++a)
    for (int b = 0; b < nz_p; ++b) {
      p.x.push_back((a + 0.5 + 0.25 * (b % 2)) * lx / nx_p);  // rows staggered
      p.z.push_back(std::atanh((2.0 * b + 1.0) / nz_p - 1.0));
      p.m.push_back(2.0 * lx / (double(nx_p) * nz_p));
    }
  return p;
}

// A deterministic irregular set: jittered lattice, perturbed sheet, unequal masses.
Particles irregular_set(int count, double lx, unsigned seed) {
  Particles p;
  auto next = [&]() {  // LCG in [0, 1)
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / double(1u << 24);
  };
  for (int i = 0; i < count; ++i) {
    const double x = lx * next();
    p.x.push_back(x);
    p.z.push_back(std::atanh(1.98 * next() - 0.99) * (1.0 + 0.2 * std::cos(2 * kPi * x / lx)));
    p.m.push_back(0.5 + next());
  }
  return p;
}

struct Forces {
  std::vector<double> ax, az, phi;
};

Forces forces(SlabGravity& g, const Particles& p) {
  Forces f;
  f.ax.resize(p.size());
  f.az.resize(p.size());
  f.phi.resize(p.size());
  g.accelerations(p.x.data(), p.z.data(), p.m.data(), p.size(), f.ax.data(), f.az.data(), f.phi.data());
  return f;
}

SlabGravityConfig particle_config(int threads = 1) {
  SlabGravityConfig cfg;
  cfg.lx = 2 * kPi;
  cfg.nx = 64;
  cfg.nz = 128;
  cfg.threads = threads;
  return cfg;
}

TEST(SlabGravityParticles, LatticeSheetGivesTheSheetField) {
  const double lx = 2 * kPi;
  const Particles p = sheet_lattice(128, 256, lx);
  std::vector<double> errors;
  for (int nz : {64, 128, 256}) {
    SlabGravityConfig cfg = particle_config();
    cfg.nx = nz / 2;
    cfg.nz = nz;
    SlabGravity g(cfg);
    const Forces f = forces(g, p);
    double z_max = 0, err = 0, err_x = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      z_max = std::max(z_max, std::abs(p.z[i]));
      err = std::max(err, std::abs(f.az[i] + 2.0 * std::tanh(p.z[i])));
      err_x = std::max(err_x, std::abs(f.ax[i]));
    }
    std::printf("[ measured ] lattice 128x256 on mesh %dx%d (dz = %.4f): max|az + 2 tanh z| / 2 = "
                "%.3e, max|ax| / 2 = %.3e\n", cfg.nx, nz, g.mesh().dz(), err / 2, err_x / 2);
    if (nz == 128) {
      EXPECT_LE(err / 2.0, kParticleFieldTolerance);
    }
    EXPECT_LE(err_x / 2.0, kRoundOff) << "a lattice uniform along x";
    // the mesh covers the particles and their stencils
    EXPECT_DOUBLE_EQ(g.mesh().z_half, g.mesh_half_height(z_max));
    EXPECT_GE(g.mesh().z_half - 1.25 * g.mesh().dz(), z_max);
    errors.push_back(err);
  }
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
}

TEST(SlabGravityParticles, TotalForceVanishesToRoundOff) {
  const Particles p = irregular_set(20000, 2 * kPi, 7u);
  SlabGravity g(particle_config());
  const Forces f = forces(g, p);
  double px = 0, pz = 0, sx = 0, sz = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    px += p.m[i] * f.ax[i];
    pz += p.m[i] * f.az[i];
    sx += std::abs(p.m[i] * f.ax[i]);
    sz += std::abs(p.m[i] * f.az[i]);
  }
  std::printf("[ measured ] momentum error: x %.3e, z %.3e (sum m a / sum |m a|)\n",
              std::abs(px) / sx, std::abs(pz) / sz);
  EXPECT_GT(sx, 0.0);
  EXPECT_LE(std::abs(px) / sx, kRoundOff);
  EXPECT_LE(std::abs(pz) / sz, kRoundOff);
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

TEST(SlabGravityParticles, MirrorSymmetricSetGivesAntisymmetricAz) {
  Particles p = irregular_set(5000, 2 * kPi, 11u);
  const std::size_t half = p.size();
  for (std::size_t i = 0; i < half; ++i) {
    p.x.push_back(p.x[i]);
    p.z.push_back(-p.z[i]);
    p.m.push_back(p.m[i]);
  }
  SlabGravity g(particle_config());
  const Forces f = forces(g, p);
  const double scale_z = max_abs(f.az), scale_x = max_abs(f.ax);
  double odd = 0, even = 0;
  for (std::size_t i = 0; i < half; ++i) {
    odd = std::max(odd, std::abs(f.az[i] + f.az[half + i]));
    even = std::max(even, std::abs(f.ax[i] - f.ax[half + i]));
  }
  EXPECT_GT(scale_x, 0.0);
  EXPECT_LE(odd / scale_z, kRoundOff);
  EXPECT_LE(even / scale_x, kRoundOff);
}

TEST(SlabGravityParticles, ShiftByOneCellInXGivesTheSameForces) {
  const SlabGravityConfig cfg = particle_config();
  const Particles p = irregular_set(5000, cfg.lx, 13u);
  Particles shifted = p;
  for (double& x : shifted.x) {
    x += cfg.lx / cfg.nx;
    if (x >= cfg.lx) x -= cfg.lx;
  }
  SlabGravity g(cfg);
  const Forces f = forces(g, p), s = forces(g, shifted);
  const double scale = std::max(max_abs(f.ax), max_abs(f.az));
  double diff = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    diff = std::max({diff, std::abs(f.ax[i] - s.ax[i]), std::abs(f.az[i] - s.az[i])});
  EXPECT_LE(diff / scale, kRoundOff);
}

// The exact field of a mass m and its periodic images in x (period lx), in 2D:
//   Phi = (four_pi_G m / 4 pi) ln[cosh(2 pi z / lx) - cos(2 pi x / lx)] + const,
//   g = -(four_pi_G m / 2 lx) (sin X, sinh Z) / (cosh Z - cos X), X = 2 pi x / lx, Z = 2 pi z / lx.
// A mass alone feels no force from its own cloud; massless probes at r cells see the exact
// field softened over the TSC stencil (a few cells).
TEST(SlabGravityParticles, PointMassFieldAndNoSelfForce) {
  SlabGravityConfig cfg;
  cfg.lx = 1.0;
  cfg.nx = cfg.nz = 64;
  cfg.z_margin = 0.0;
  SlabGravity g(cfg);
  const double z_half = 0.5, reach = z_half * (1.0 - 2.5 / cfg.nz), cell = cfg.lx / cfg.nx;
  const double x0 = 0.3 + 0.37 * cell, z0 = -0.05 + 0.21 * cell, mass = 1.0;
  Particles p;  // the mass, two massless anchors fixing the mesh (dz = dx), the probes
  p.x = {x0, 0.0, 0.0};
  p.z = {z0, reach, -reach};
  p.m = {mass, 0.0, 0.0};
  const std::vector<double> radii = {1, 2, 4, 8, 16};
  const int angles = 16;
  for (double r : radii)
    for (int a = 0; a < angles; ++a) {
      const double t = 2 * kPi * (a + 0.3) / angles;
      p.x.push_back(x0 + r * cell * std::cos(t));
      p.z.push_back(z0 + r * cell * std::sin(t));
      p.m.push_back(0.0);
    }
  const Forces f = forces(g, p);
  ASSERT_NEAR(g.mesh().z_half, z_half, 1e-14);
  const double field_scale = kFourPiG * mass / (2 * cfg.lx);  // the sheet field of the mass
  EXPECT_LE(std::hypot(f.ax[0], f.az[0]) / field_scale, kRoundOff) << "self-force";
  std::vector<double> worst(radii.size(), 0.0);
  for (std::size_t i = 3; i < p.size(); ++i) {
    const double X = 2 * kPi * (p.x[i] - x0) / cfg.lx, Z = 2 * kPi * (p.z[i] - z0) / cfg.lx;
    const double d = std::cosh(Z) - std::cos(X);
    const double gx = -field_scale * std::sin(X) / d, gz = -field_scale * std::sinh(Z) / d;
    const double err = std::hypot(f.ax[i] - gx, f.az[i] - gz) / std::hypot(gx, gz);
    const std::size_t ring = (i - 3) / angles;
    worst[ring] = std::max(worst[ring], err);
  }
  for (std::size_t k = 0; k < radii.size(); ++k)
    std::printf("[ measured ] point mass, probes at %2.0f cells: max |g - exact| / |exact| = %.3e\n",
                radii[k], worst[k]);
  EXPECT_LE(worst[3], kPointMassTolerance8Cells);
  EXPECT_LT(worst[4], worst[3]) << "the error falls with the distance";
}

TEST(SlabGravityParticles, ThreadCountDoesNotChangeTheBits) {
#ifndef ADL_HAVE_OPENMP
  GTEST_SKIP() << "built without OpenMP";
#endif
  const Particles p = irregular_set(20000, 2 * kPi, 17u);
  SlabGravity one(particle_config(1)), three(particle_config(3));
  const Forces a = forces(one, p), b = forces(three, p);
  EXPECT_EQ(0, std::memcmp(a.ax.data(), b.ax.data(), p.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(a.az.data(), b.az.data(), p.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(a.phi.data(), b.phi.data(), p.size() * sizeof(double)));
}

// 4. Bad input.
void expect_config_refused(const SlabGravityConfig& cfg, const std::string& field) {
  try {
    SlabGravity g(cfg);
    ADD_FAILURE() << field << " accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(SlabGravityInput, BadConfigurationIsRefusedNamingTheField) {
  SlabGravityConfig c;
  c.nx = 3;
  expect_config_refused(c, "nx");
  c = SlabGravityConfig();
  c.nz = 2;
  expect_config_refused(c, "nz");
  for (double lx : {0.0, -1.0, std::nan("")}) {
    c = SlabGravityConfig();
    c.lx = lx;
    expect_config_refused(c, "lx");
  }
  c = SlabGravityConfig();
  c.z_margin = -0.1;
  expect_config_refused(c, "z_margin");
  c = SlabGravityConfig();
  c.threads = 0;
  expect_config_refused(c, "threads");
  c = SlabGravityConfig();
  c.nx = c.nz = 4;
  EXPECT_NO_THROW(SlabGravity{c});
}

void expect_particles_refused(Particles p, const std::string& name) {
  SlabGravity g(particle_config());
  try {
    forces(g, p);
    ADD_FAILURE() << name << " accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(SlabGravityInput, NonFiniteParticleIsRefusedNamingIt) {
  const Particles ok = irregular_set(100, 2 * kPi, 19u);
  Particles p = ok;
  p.x[5] = std::nan("");
  expect_particles_refused(p, "x[5]");
  p = ok;
  p.z[7] = INFINITY;
  expect_particles_refused(p, "z[7]");
  p = ok;
  p.m[2] = std::nan("");
  expect_particles_refused(p, "m[2]");
}

TEST(SlabGravityInput, PointsOutsideTheMeshAreRefused) {
  SlabGravity g(particle_config());
  const SlabGravityConfig& c = g.config();
  std::vector<double> cells(std::size_t(c.nx) * c.nz, 1.0);
  const double z_half = 2.0, inside = z_half * (1 - 2.5 / c.nz), x = 1.0;
  double ax, az;
  EXPECT_NO_THROW(g.accelerations_from_mesh_density(cells.data(), z_half, &x, &inside, 1, &ax, &az));
  const double outside = z_half * (1 - 2.0 / c.nz);  // its stencil would leave the mesh
  EXPECT_THROW(g.accelerations_from_mesh_density(cells.data(), z_half, &x, &outside, 1, &ax, &az),
               std::out_of_range);
}

}  // namespace
