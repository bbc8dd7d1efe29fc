#include "app/pictures/layer2d_map.hpp"

#include <algorithm>
#include <cmath>

#include "render/colormap.hpp"
#include "solver/sph2d/kernel2d.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::app {

std::vector<double> layer2d_density_grid(const sph2d::Sph2dSolver& s, int nx, int nz,
                                         double* z_half) {
  const auto& n = s.neutrals();
  const double lx = s.config().lx;
  double zmax = 0;
  for (size_t a = 0; a < n.size(); ++a) zmax = std::max(zmax, std::abs(n.z[a]) + 2.0 * n.h[a]);
  const double dx = lx / nx, dz = 2.0 * zmax / nz;
  std::vector<double> rho(size_t(nx) * size_t(nz), 0.0);
  for (size_t a = 0; a < n.size(); ++a) {
    const double h = n.h[a], r = 2.0 * h;
    const int j0 = std::max(0, int(std::floor((zmax - n.z[a] - r) / dz)));
    const int j1 = std::min(nz - 1, int(std::floor((zmax - n.z[a] + r) / dz)));
    const int i0 = int(std::floor((n.x[a] - r) / dx)), i1 = int(std::floor((n.x[a] + r) / dx));
    for (int j = j0; j <= j1; ++j) {
      const double zc = zmax - (j + 0.5) * dz;
      for (int i = i0; i <= i1; ++i) {
        const int ic = ((i % nx) + nx) % nx;
        const double xc = (i + 0.5) * dx;  // the image of the pixel next to particle a
        const double d = std::hypot(xc - n.x[a], zc - n.z[a]);
        if (d < r) rho[size_t(j) * size_t(nx) + size_t(ic)] += n.m[a] * sph2d::kernel2d(d, h);
      }
    }
  }
  if (z_half) *z_half = zmax;
  return rho;
}

render::Image layer2d_density_map(const sph2d::Sph2dSolver& s, int width, int height,
                                  const Layer2dMapRange& range) {
  const int bar = std::max(8, width / 40), gap = bar / 2;
  const int nx = std::max(1, width - bar - 2 * gap), nz = std::max(1, height);
  const std::vector<double> rho = layer2d_density_grid(s, nx, nz, nullptr);
  const render::ColourMap& cmap = render::colour_map("viridis");
  render::Image img;
  img.width = width;
  img.height = height;
  img.rgba.assign(size_t(width) * size_t(height) * 4, 255);
  auto put = [&](int x, int y, const std::uint8_t* c) {
    std::uint8_t* p = &img.rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
    p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
  };
  const std::uint8_t empty[3] = {32, 32, 32};
  const double span = range.log_rho_max - range.log_rho_min;
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      const double v = rho[size_t(j) * size_t(nx) + size_t(i)];
      put(i, j, v > 0 ? cmap.at((std::log10(v) - range.log_rho_min) / span) : empty);
    }
  for (int j = 0; j < height; ++j)  // colour bar, high at the top
    for (int i = width - bar; i < width; ++i) put(i, j, cmap.at(1.0 - (j + 0.5) / height));
  return img;
}

}  // namespace adl::app
