// The exact SPH interpolation onto pixels (solver/sph2d/map_splat.hpp) and the layer's maps
// (layer_maps.hpp): kernel-sum exactness, mass, periodicity, determinism (docs/maps2d.md).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "solver/sph2d/kernel2d.hpp"
#include "solver/sph2d/layer_maps.hpp"
#include "solver/sph2d/map_splat.hpp"

namespace {
using namespace adl::sph2d;

constexpr double kRoundOff = 1e-12;  // relative: sums of O(100) shares per pixel

struct Cloud {
  std::vector<double> x, z, h, w, a;
  KernelSources sources(bool with_value = false) const {
    return {x.data(), z.data(), h.data(), w.data(), with_value ? a.data() : nullptr, x.size()};
  }
  void add(double xi, double zi, double hi, double wi, double ai = 0.0) {
    x.push_back(xi), z.push_back(zi), h.push_back(hi), w.push_back(wi), a.push_back(ai);
  }
};

// A square lattice of spacing d filling x in [0, lx) and |z| < z_half, density rho0.
Cloud lattice(double lx, double z_half, double d, double rho0, double eta) {
  Cloud c;
  for (double z = -z_half + 0.5 * d; z < z_half; z += d)
    for (double x = 0.5 * d; x < lx; x += d) c.add(x, z, eta * d, rho0 * d * d, 1.0);
  return c;
}

std::vector<double> splat(const Cloud& c, const PixelGrid& g, int threads = 1) {
  std::vector<double> out(g.size(), 0.0);
  splat_kernels(c.sources(), g, out.data(), nullptr, threads);
  return out;
}

double integral(const std::vector<double>& map, const PixelGrid& g) {
  double s = 0;
  for (double v : map) s += v;
  return s * g.dx() * g.dz();
}

// The table is the kernel's integral: 4 H(2, 2) = 1, H odd in each argument and saturating.
TEST(MapSplat, QuadrantTableIsTheKernelsIntegral) {
  EXPECT_NEAR(4.0 * kernel_quadrant_integral(2.0, 2.0), 1.0, 1e-15);
  EXPECT_EQ(kernel_quadrant_integral(3.0, 5.0), kernel_quadrant_integral(2.0, 2.0));
  EXPECT_EQ(kernel_quadrant_integral(-0.7, 0.4), -kernel_quadrant_integral(0.7, 0.4));
  // a small square at the centre holds W(0) times its area (W'(0) = 0)
  const double e = 1e-2;
  EXPECT_NEAR(4.0 * kernel_quadrant_integral(e, e) / (4 * e * e), kernel2d(0.0, 1.0), 2e-4);
}

// A single particle's map integrates to its weight, whatever its size against a pixel
// (0.1 to 40 pixels, the kernel inside the map's z range) and wherever it sits, across the periodic edge too.
TEST(MapSplat, SingleParticleIntegratesToItsMass) {
  PixelGrid g;
  g.nx = 200, g.nz = 200, g.x0 = 0, g.x1 = 10, g.z0 = -5, g.z1 = 5;
  for (double h_pixels : {0.1, 0.7, 3.0, 12.0, 40.0})
    for (double x : {5.013, 0.02, 9.97}) {
      Cloud c;
      const double h = h_pixels * g.dx();
      c.add(x, 0.0371, h, 2.5);
      const auto map = splat(c, g);
      EXPECT_NEAR(integral(map, g), 2.5, 2.5 * kRoundOff) << "h = " << h_pixels << " px, x = " << x;
    }
}

// Pixels that are the lattice's cells: each holds the cell average of the lattice's kernel
// sum, which is rho0 exactly (every particle's kernel integrates to 1 over the tiling).
TEST(MapSplat, UniformLatticeGivesItsDensityOnItsCells) {
  const double d = 0.25, lx = 8.0, z_half = 2.0, rho0 = 0.7;
  const Cloud c = lattice(lx, z_half, d, rho0, 1.2);
  PixelGrid g;
  g.nx = int(lx / d), g.nz = int(2 * z_half / d);
  g.x0 = 0, g.x1 = lx, g.z0 = -z_half, g.z1 = z_half;
  const auto map = splat(c, g);
  const int edge = 3;  // rows within 2h of the lattice's z edge see fewer particles
  for (int j = edge; j < g.nz - edge; ++j)
    for (int i = 0; i < g.nx; ++i)
      ASSERT_NEAR(map[size_t(j) * g.nx + i], rho0, rho0 * kRoundOff) << i << "," << j;
}

// Finer pixels than the lattice resolve the kernel sum's ripple; their average over a
// lattice cell is still rho0 and each one agrees with a direct Gauss quadrature of
// sum_b m_b W over the pixel to the table's resolution (h / 128).
TEST(MapSplat, PixelsHoldTheKernelSumsAverage) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0.0, 4.0), uz(-1.0, 1.0), uh(0.08, 0.4);
  Cloud c;
  for (int k = 0; k < 60; ++k) c.add(ux(rng), uz(rng), uh(rng), 0.5 + 0.01 * k);
  PixelGrid g;
  g.nx = 64, g.nz = 40, g.x0 = 0, g.x1 = 4, g.z0 = -1.25, g.z1 = 1.25;
  const auto map = splat(c, g);
  const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                        0.8611363115940526};
  const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                        0.3478548451374538};
  double largest = 0, worst = 0;
  for (int j = 0; j < g.nz; ++j)
    for (int i = 0; i < g.nx; ++i) {
      double direct = 0;  // 4 x 4 sub-cells of 4 x 4 Gauss points
      for (int sj = 0; sj < 4; ++sj)
        for (int si = 0; si < 4; ++si)
          for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) {
              const double x = g.x0 + (i + (si + 0.5 + 0.5 * gx[a]) / 4) * g.dx();
              const double z = g.z1 - (j + (sj + 0.5 + 0.5 * gx[b]) / 4) * g.dz();
              for (size_t p = 0; p < c.x.size(); ++p)
                for (double shift : {-4.0, 0.0, 4.0})
                  direct += gw[a] * gw[b] / (4 * 16) * c.w[p] *
                            kernel2d(std::hypot(x - c.x[p] - shift, z - c.z[p]), c.h[p]);
            }
      largest = std::max(largest, direct);
      worst = std::max(worst, std::abs(map[size_t(j) * g.nx + i] - direct));
    }
  ASSERT_GT(largest, 0);
  EXPECT_LT(worst / largest, 2e-4) << "largest pixel " << largest;  // measured 2.2e-5
}

// The same bits for 1, 2 and 3 threads and for a second call.
TEST(MapSplat, DeterministicForAnyThreadCount) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 6.0), uz(-2.0, 2.0), uh(0.02, 0.5);
  Cloud c;
  for (int k = 0; k < 3000; ++k) c.add(ux(rng), uz(rng), uh(rng), 1.0, uz(rng));
  PixelGrid g;
  g.nx = 300, g.nz = 170, g.x0 = 0, g.x1 = 6, g.z0 = -2.5, g.z1 = 2.5;
  std::vector<double> w1(g.size(), 0.0), a1(g.size(), 0.0);
  splat_kernels(c.sources(true), g, w1.data(), a1.data(), 1);
  for (int threads : {1, 2, 3}) {
    std::vector<double> w(g.size(), 0.0), a(g.size(), 0.0);
    splat_kernels(c.sources(true), g, w.data(), a.data(), threads);
    EXPECT_EQ(w, w1) << threads << " threads";
    EXPECT_EQ(a, a1) << threads << " threads";
  }
}

TEST(MapSplat, RefusesAnEmptyGrid) {
  Cloud c;
  c.add(0.5, 0, 0.1, 1);
  PixelGrid g;
  g.nx = 0, g.nz = 10;
  std::vector<double> out(10);
  EXPECT_THROW(splat_kernels(c.sources(), g, out.data(), nullptr, 1), std::invalid_argument);
}

// The layer's quantities on a uniform lattice of neutrals and ions: density and B are the
// lattice's (on its cells), the normalised ones the particles' constant value, and nothing
// (NaN) far outside.
TEST(LayerMaps, UniformLayerGivesItsValues) {
  const double d = 0.25, lx = 8.0, z_half = 2.0, rho0 = 0.7, B0 = 0.4, vd = 0.3, tau = 0.15;
  const Cloud c = lattice(lx, z_half, d, rho0, 1.2);
  Neutrals2d n;
  n.resize(c.x.size());
  Ions2d ions;
  ions.resize(c.x.size());
  for (size_t a = 0; a < c.x.size(); ++a) {
    n.x[a] = ions.x[a] = c.x[a];
    n.z[a] = ions.z[a] = c.z[a];
    n.h[a] = ions.h[a] = c.h[a];
    n.m[a] = c.w[a];
    n.rho[a] = ions.rho_n[a] = rho0;
    n.vx[a] = 0.6 * vd * tau, n.vz[a] = 0.8 * vd * tau;  // |v| / tau = vd
    ions.flux[a] = B0 * d * d;
    ions.B[a] = B0;
    ions.vdx[a] = 0.8 * vd * tau / 2, ions.vdz[a] = -0.6 * vd * tau / 2;  // 2 |v_d| / tau = vd
    ions.rho_i[a] = std::sqrt(rho0);
  }
  LayerMapInput in{&n, &ions, tau, 1e-3, 2};
  PixelGrid g = layer_pixel_grid(lx, 2 * z_half, int(lx / d), int(4 * z_half / d));
  const size_t centre = size_t(g.nz / 2) * g.nx + 5, outside = 3;  // row 0 is z = 4, empty
  auto at = [&](MapQuantity q, size_t p) { return layer_map(in, q, g)[p]; };
  EXPECT_NEAR(at(MapQuantity::Density, centre), rho0, rho0 * kRoundOff);
  EXPECT_NEAR(at(MapQuantity::Field, centre), B0, B0 * kRoundOff);
  EXPECT_NEAR(at(MapQuantity::Drift, centre), vd, vd * kRoundOff);
  EXPECT_NEAR(at(MapQuantity::Speed, centre), vd, vd * kRoundOff);
  EXPECT_NEAR(at(MapQuantity::VelocityX, centre), 0.6 * vd, vd * kRoundOff);
  EXPECT_NEAR(at(MapQuantity::VelocityZ, centre), 0.8 * vd, vd * kRoundOff);
  const double xi = 1e-3 * std::sqrt(rho0) / rho0;
  EXPECT_NEAR(at(MapQuantity::IonFraction, centre), xi, xi * kRoundOff);
  EXPECT_EQ(at(MapQuantity::Density, outside), 0.0);
  EXPECT_TRUE(std::isnan(at(MapQuantity::Drift, outside)));
  const VectorMap v = layer_vector_map(in, ArrowField::Drift, g);
  EXPECT_NEAR(v.ux[centre], 0.8 * vd, vd * kRoundOff);
  EXPECT_NEAR(v.uz[centre], -0.6 * vd, vd * kRoundOff);
}

TEST(LayerMaps, UnknownQuantityNamesTheAllowedOnes) {
  EXPECT_EQ(parse_map_quantity("B"), MapQuantity::Field);
  try {
    parse_map_quantity("T");
    FAIL() << "T was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("density, B, drift, ion_fraction, speed, vx, vz"), std::string::npos);
  }
}

}  // namespace
