#include "solver/sph2d/cell_grid.hpp"

#include <stdexcept>
#include <string>

namespace adl::sph2d {

void CellGrid::build(const double* x, const double* z, const double* h, size_t n, double lx,
                     double cell_size) {
  x_ = x;
  z_ = z;
  h_ = h;
  lx_ = lx;
  double zmin = 0, zmax = 0;
  max_h_ = 0;
  for (size_t a = 0; a < n; ++a) {
    zmin = std::min(zmin, z[a]);
    zmax = std::max(zmax, z[a]);
  }
  ncx_ = std::max(1, std::min(4096, int(lx / cell_size)));
  cx_ = lx / ncx_;
  band_ = std::max(cell_size, (zmax - zmin) / 4096.0 + 1e-300);
  z0_ = zmin;
  nbands_ = std::max(1, int((zmax - zmin) / band_) + 1);
  const size_t cells = size_t(nbands_) * size_t(ncx_);
  start_.assign(cells + 1, 0);
  band_hmax_.assign(size_t(nbands_), 0.0);
  cell_of_.resize(n);
  order_.resize(n);
  for (size_t a = 0; a < n; ++a) {
    const int j = std::min(nbands_ - 1, int((z[a] - z0_) / band_));
    const int i = std::min(ncx_ - 1, std::max(0, int(x[a] / cx_)));
    cell_of_[a] = size_t(j) * size_t(ncx_) + size_t(i);
    ++start_[cell_of_[a] + 1];
  }
  refresh_reach(h, n);
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  // stable placement: the particles of a cell in index order (deterministic sums)
  next_.assign(start_.begin(), start_.end() - 1);
  for (size_t a = 0; a < n; ++a) order_[next_[cell_of_[a]]++] = a;
}

void CellGrid::refresh_reach(const double* h, size_t n) {
  h_ = h;
  std::fill(band_hmax_.begin(), band_hmax_.end(), 0.0);
  max_h_ = 0.0;
  for (size_t a = 0; a < n; ++a) {
    const size_t j = cell_of_[a] / size_t(ncx_);
    band_hmax_[j] = std::max(band_hmax_[j], h[a]);
    max_h_ = std::max(max_h_, h[a]);
  }
  if (!(4.0 * max_h_ < lx_))
    throw std::runtime_error("sph2d: the largest smoothing length " + std::to_string(max_h_) +
                             " reaches over half the box (L_x = " + std::to_string(lx_) +
                             "); raise sph2d_box or sph2d_particles");
}

}  // namespace adl::sph2d
