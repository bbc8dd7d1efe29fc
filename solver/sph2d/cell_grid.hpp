#pragma once
// Neighbour search of the 2D layer: a cell list periodic in x, in bands of z. Each band keeps
// the largest smoothing length of its particles, so a symmetric search (every b with
// r_ab < 2 max(h_a, h_b)) visits only the bands and cells that can hold such a b, while the
// layer's h grows tenfold from the mid-plane to the surface. Counting sort, no allocation
// once the arrays have reached their size.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace adl::sph2d {

class CellGrid {
 public:
  // Bins n particles (x in [0, lx)) in cells of about cell_size; h is kept for the bands' reach.
  void build(const double* x, const double* z, const double* h, size_t n, double lx,
             double cell_size);
  // The bands' reach from the particles' smoothing lengths now (after h has changed; the
  // binning stays): a symmetric search must see every b with r_ab < 2 h_b.
  void refresh_reach(const double* h, size_t n);
  double lx() const { return lx_; }
  double max_h() const { return max_h_; }

  // Calls f(b, dx, dz, r2) for every particle b (self included) with r_ab < reach_ab,
  // reach_ab = 2 max(h_a, h_b) (symmetric) or 2 h_a (gather); dx = x_a - x_b wrapped to
  // the nearest image, dz = z_a - z_b. Requires 2 max h < lx / 2 (one image).
  template <class F>
  void for_each_near(double xa, double za, double ha, bool symmetric, F&& f) const;

 private:
  double lx_ = 1, z0_ = 0, band_ = 1, cx_ = 1, max_h_ = 0;
  int nbands_ = 0, ncx_ = 0;
  std::vector<size_t> start_, order_, cell_of_, next_;
  std::vector<double> band_hmax_;
  const double *x_ = nullptr, *z_ = nullptr, *h_ = nullptr;
};

template <class F>
void CellGrid::for_each_near(double xa, double za, double ha, bool symmetric, F&& f) const {
  const double reach_all = 2.0 * (symmetric ? std::max(ha, max_h_) : ha);
  const int j0 = std::max(0, int(std::floor((za - reach_all - z0_) / band_)));
  const int j1 = std::min(nbands_ - 1, int(std::floor((za + reach_all - z0_) / band_)));
  for (int j = j0; j <= j1; ++j) {
    const double reach = 2.0 * (symmetric ? std::max(ha, band_hmax_[j]) : ha);
    const double lo = z0_ + j * band_, hi = lo + band_;
    const double dz_min = za < lo ? lo - za : (za > hi ? za - hi : 0.0);
    if (dz_min >= reach) continue;
    int i0 = int(std::floor((xa - reach) / cx_)), i1 = int(std::floor((xa + reach) / cx_));
    if (i1 - i0 + 1 > ncx_) i1 = i0 + ncx_ - 1;
    for (int i = i0; i <= i1; ++i) {
      const int ic = ((i % ncx_) + ncx_) % ncx_;
      const size_t c = size_t(j) * size_t(ncx_) + size_t(ic);
      for (size_t s = start_[c]; s < start_[c + 1]; ++s) {
        const size_t b = order_[s];
        double dx = xa - x_[b];
        dx -= lx_ * std::nearbyint(dx / lx_);
        const double dz = za - z_[b];
        const double r2 = dx * dx + dz * dz;
        const double rb = 2.0 * (symmetric ? std::max(ha, h_[b]) : ha);
        if (r2 < rb * rb) f(b, dx, dz, r2);
      }
    }
  }
}

}  // namespace adl::sph2d
