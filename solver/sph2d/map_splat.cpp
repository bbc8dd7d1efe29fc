// Exact kernel splat (map_splat.hpp): the cumulative table, then per particle the corner
// values of H on the pixel corners it covers and their four-corner differences.
#include "solver/sph2d/map_splat.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "solver/sph2d/kernel2d.hpp"

namespace adl::sph2d {
namespace {

constexpr int kTableN = 256;                 // cells per axis over [0, 2]
constexpr double kTableStep = 2.0 / kTableN;  // h / 128
constexpr int kRowBands = 32;                 // rows split into this many bands (any thread count)

// H at the nodes (i, j) * kTableStep, row-major (j slow), normalised so that 4 H(2, 2) = 1.
struct CumulativeTable {
  std::vector<double> h;
  CumulativeTable() : h(size_t(kTableN + 1) * (kTableN + 1), 0.0) {
    // 6-point Gauss-Legendre per cell and axis (the kernel is C2; its kinks at r = h, 2h
    // leave errors far below the bilinear reading's)
    static const double gx[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                 0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
    static const double gw[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                 0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
    const int m = kTableN + 1;
    for (int j = 0; j < kTableN; ++j)
      for (int i = 0; i < kTableN; ++i) {
        double cell = 0.0;
        for (int a = 0; a < 6; ++a)
          for (int b = 0; b < 6; ++b) {
            const double u = (i + 0.5 + 0.5 * gx[a]) * kTableStep;
            const double v = (j + 0.5 + 0.5 * gx[b]) * kTableStep;
            cell += gw[a] * gw[b] * kernel2d(std::sqrt(u * u + v * v), 1.0);
          }
        cell *= 0.25 * kTableStep * kTableStep;
        h[size_t(j + 1) * m + i + 1] = h[size_t(j) * m + i + 1] + h[size_t(j + 1) * m + i] -
                                       h[size_t(j) * m + i] + cell;
      }
    const double total = 4.0 * h.back();
    for (double& v : h) v /= total;
  }
};

const CumulativeTable& table() {
  static const CumulativeTable t;
  return t;
}

// Where a corner coordinate a (units of h) reads the table: node, fraction, sign.
struct Read {
  int i;
  double f, s;
};
inline Read read_of(double a) {
  Read r;
  r.s = a < 0.0 ? -1.0 : 1.0;
  const double p = std::min(std::abs(a), 2.0) * (1.0 / kTableStep);
  r.i = std::min(int(p), kTableN - 1);
  r.f = p - r.i;
  return r;
}

// Scratch of one thread, sized for the widest kernel.
struct Scratch {
  std::vector<Read> col;
  std::vector<double> d_top, d_bottom;
  explicit Scratch(size_t cols) : col(cols + 1), d_top(cols), d_bottom(cols) {}
};

// Half-width (units of h) of the columns whose pixels can meet the tabulated kernel at
// |v| >= v_min: the disc r < 2 widened by two table cells (the table's kernel is constant
// per cell, so it reaches a cell diagonal beyond r = 2).
inline double chord(double v_min) {
  constexpr double r = 2.0 + 2.0 * kTableStep;
  return v_min < r ? std::sqrt(r * r - v_min * v_min) : 0.0;
}
// Smallest |v| over [a, b] (either order).
inline double nearest(double a, double b) {
  return (a < 0.0) != (b < 0.0) ? 0.0 : std::min(std::abs(a), std::abs(b));
}

// One particle's pixel averages over the rows [band0, band1) of the grid.
void splat_one(const KernelSources& s, size_t b, const PixelGrid& g, int band0, int band1,
               double* sum_w, double* sum_wa, Scratch& sc) {
  const double h = s.h[b], w = s.weight[b];
  if (!(h > 0.0) || w == 0.0) return;
  const double xb = s.x[b], zb = s.z[b], r = 2.0 * h, dx = g.dx(), dz = g.dz();
  // corner rows l (at z1 - l dz) and columns k (at x0 + k dx) around the support
  int l0 = int(std::floor((g.z1 - zb - r) / dz)), l1 = int(std::ceil((g.z1 - zb + r) / dz));
  l0 = std::max(l0, band0);
  l1 = std::min(l1, band1);
  if (l1 <= l0) return;
  int k0 = int(std::floor((xb - r - g.x0) / dx)), k1 = int(std::ceil((xb + r - g.x0) / dx));
  if (!g.periodic_x) k0 = std::max(k0, 0), k1 = std::min(k1, g.nx);
  if (k1 <= k0) return;
  const int cols = k1 - k0;
  const double inv_h = 1.0 / h;
  for (int c = 0; c <= cols; ++c) sc.col[c] = read_of((g.x0 + (k0 + c) * dx - xb) * inv_h);
  const double* T = table().h.data();
  constexpr int m = kTableN + 1;
  auto v_of = [&](int l) { return (g.z1 - l * dz - zb) * inv_h; };
  // the pixel columns [c0, c1) within the chord at |v| >= v_min
  const double u_centre = (xb - g.x0) / dx - k0, h_dx = h / dx;
  auto columns = [&](double v_min, int& c0, int& c1) {
    const double half = chord(v_min) * h_dx;
    c0 = std::max(0, int(std::floor(u_centre - half)));
    c1 = std::min(cols, int(std::ceil(u_centre + half)));
  };
  // x differences of H along corner row l, d[c] = H(u_{c+1}) - H(u_c) for c in [c0, c1)
  auto corner_row = [&](int l, double v_min, double* d) {
    int c0, c1;
    columns(v_min, c0, c1);
    const Read rv = read_of(v_of(l));
    const double* t0 = T + size_t(rv.i) * m;
    const double* t1 = t0 + m;
    const double fv = rv.f, sv = rv.s;
    double prev = 0.0;
    for (int c = c0; c <= c1; ++c) {
      const Read& ru = sc.col[c];
      const double a0 = t0[ru.i] + ru.f * (t0[ru.i + 1] - t0[ru.i]);
      const double a1 = t1[ru.i] + ru.f * (t1[ru.i + 1] - t1[ru.i]);
      const double v = sv * ru.s * (a0 + fv * (a1 - a0));
      if (c > c0) d[c - 1] = v - prev;
      prev = v;
    }
  };
  // corner row l serves pixel rows l - 1 and l: its chord is the wider of theirs
  auto corner_v_min = [&](int l) {
    return std::min(nearest(v_of(l - 1), v_of(l)), nearest(v_of(l), v_of(l + 1)));
  };
  const double scale = w / (dx * dz);
  const double wa = s.value ? scale * s.value[b] : 0.0;
  double* top = sc.d_top.data();
  double* bottom = sc.d_bottom.data();
  corner_row(l0, corner_v_min(l0), top);
  for (int l = l0; l < l1; ++l) {  // pixel row l lies between corner rows l and l + 1
    corner_row(l + 1, corner_v_min(l + 1), bottom);
    int c0, c1;
    columns(nearest(v_of(l), v_of(l + 1)), c0, c1);
    double* row_w = sum_w + size_t(l) * g.nx;
    double* row_wa = sum_wa ? sum_wa + size_t(l) * g.nx : nullptr;
    // contiguous runs of pixels between the periodic wraps
    for (int c = c0; c < c1;) {
      const int k = k0 + c, p = (k % g.nx + g.nx) % g.nx, run = std::min(c1 - c, g.nx - p);
      double* pw = row_w + p;
      const double* t = top + c;
      const double* u = bottom + c;
      for (int q = 0; q < run; ++q) pw[q] += scale * (t[q] - u[q]);
      if (row_wa) {
        double* pa = row_wa + p;
        for (int q = 0; q < run; ++q) pa[q] += wa * (t[q] - u[q]);
      }
      c += run;
    }
    std::swap(top, bottom);
  }
}

}  // namespace

double kernel_quadrant_integral(double u, double v) {
  const Read ru = read_of(u), rv = read_of(v);
  const double* T = table().h.data();
  constexpr int m = kTableN + 1;
  const double* t0 = T + size_t(rv.i) * m;
  const double* t1 = t0 + m;
  const double a0 = t0[ru.i] + ru.f * (t0[ru.i + 1] - t0[ru.i]);
  const double a1 = t1[ru.i] + ru.f * (t1[ru.i + 1] - t1[ru.i]);
  return ru.s * rv.s * (a0 + rv.f * (a1 - a0));
}

void splat_kernels(const KernelSources& s, const PixelGrid& g, double* sum_w, double* sum_wa,
                   int threads) {
  if (g.nx < 1 || g.nz < 1 || !(g.x1 > g.x0) || !(g.z1 > g.z0))
    throw std::invalid_argument("splat_kernels: the pixel grid is empty or inverted");
  if (!s.value) sum_wa = nullptr;
  double h_max = 0.0;
  for (size_t b = 0; b < s.n; ++b) h_max = std::max(h_max, s.h[b]);
  const size_t cols = size_t(std::ceil(4.0 * h_max / g.dx())) + 3;
  table();  // built once, before the threads read it
  const int bands = std::min(kRowBands, g.nz);
  [[maybe_unused]] const int n_threads = std::max(1, threads);
#ifdef ADL_HAVE_OPENMP
#pragma omp parallel num_threads(n_threads)
#endif
  {
    Scratch sc(cols);
#ifdef ADL_HAVE_OPENMP
#pragma omp for schedule(dynamic, 1)
#endif
    for (int band = 0; band < bands; ++band) {
      const int r0 = int(long(g.nz) * band / bands), r1 = int(long(g.nz) * (band + 1) / bands);
      const double z_top = g.z1 - r0 * g.dz(), z_bottom = g.z1 - r1 * g.dz();
      for (size_t b = 0; b < s.n; ++b) {
        const double r = 2.0 * s.h[b];
        if (s.z[b] - r > z_top || s.z[b] + r < z_bottom) continue;
        splat_one(s, b, g, r0, r1, sum_w, sum_wa, sc);
      }
    }
  }
}

}  // namespace adl::sph2d
