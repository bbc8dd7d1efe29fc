#pragma once
// Exact SPH interpolation of particle data onto a grid of pixels (as splash renders, Price
// 2007): every particle's M4 kernel (kernel2d.hpp) is integrated over each pixel it covers,
// and the pixel holds the average over its area,
//   pixel = (1 / A_pixel) int_pixel sum_b w_b W(r - r_b, h_b) dA.
// The integral comes from a table of the kernel's cumulative integral H(u, v) over the
// quadrant [0, u] x [0, v] (u, v in units of h): a pixel's share is the four-corner
// difference of H, so the shares of one particle telescope to exactly its weight wherever
// the kernel lies inside the map, and a kernel smaller than a pixel still lands in it.
// Periodic in x when asked. Deterministic: each pixel sums its particles in index order,
// for any thread count.
#include <cstddef>

namespace adl::sph2d {

struct PixelGrid {
  int nx = 0, nz = 0;
  double x0 = 0.0, x1 = 1.0;  // x range; periodic_x: x1 - x0 is the period
  double z0 = -1.0, z1 = 1.0;  // row 0 is the top row (at z1), row nz - 1 the bottom (z0)
  bool periodic_x = true;
  double dx() const { return (x1 - x0) / nx; }
  double dz() const { return (z1 - z0) / nz; }
  double x_centre(int i) const { return x0 + (i + 0.5) * dx(); }
  double z_centre(int j) const { return z1 - (j + 0.5) * dz(); }
  size_t size() const { return size_t(nx) * size_t(nz); }
};

struct KernelSources {
  const double* x = nullptr;
  const double* z = nullptr;
  const double* h = nullptr;
  const double* weight = nullptr;  // w_b: m_b (a density), Phi_b (B), m_b / rho_b (a volume)
  const double* value = nullptr;   // a_b, for sum w_b a_b W; may be null
  size_t n = 0;
};

// Adds to sum_w[j * nx + i] the pixel average of sum_b w_b W(r - r_b, h_b), and, when sum_wa
// and s.value are given, to sum_wa that of sum_b w_b a_b W. Particles with h <= 0 or w = 0
// are skipped. Throws std::invalid_argument on an empty or inverted grid.
void splat_kernels(const KernelSources& s, const PixelGrid& g, double* sum_w, double* sum_wa,
                   int threads);

// The fraction of the kernel's integral over the quadrant [0, u] x [0, v] (u, v in units of
// h, clamped to the support 2): the table the splat reads, bilinear between its nodes; odd
// in u and in v; 1/4 at (2, 2).
double kernel_quadrant_integral(double u, double v);

}  // namespace adl::sph2d
