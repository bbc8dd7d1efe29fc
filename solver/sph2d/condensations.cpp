#include "solver/sph2d/condensations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::sph2d {

namespace {

int column_of(double x, double lx, int bins) {
  double u = std::fmod(x, lx);
  if (u < 0) u += lx;
  return std::min(bins - 1, int(u / lx * bins));
}

}  // namespace

CondensationReport find_condensations(const Sph2dSolver& s, double threshold) {
  const Sph2dConfig& cfg = s.config();
  const auto& n = s.neutrals();
  const auto& ions = s.ions();
  CondensationReport out;
  const int bins = std::max(16, int(std::lround(cfg.lx / (0.5 * cfg.z_inf))));
  out.bins = bins;
  std::vector<double> mass(size_t(bins), 0.0), flux(size_t(bins), 0.0), peak(size_t(bins), 0.0);
  for (size_t a = 0; a < n.size(); ++a) {
    const int j = column_of(n.x[a], cfg.lx, bins);
    mass[size_t(j)] += n.m[a];
    peak[size_t(j)] = std::max(peak[size_t(j)], n.rho[a]);
  }
  for (size_t a = 0; a < ions.size(); ++a) flux[size_t(column_of(ions.x[a], cfg.lx, bins))] += ions.flux[a];
  double total_mass = 0;
  for (double m : mass) total_mass += m;
  const double mean = total_mass / bins;
  if (!(mean > 0)) return out;
  const double flux_initial = s.flux_carried() + s.flux_escaped();
  const double ratio0 = flux_initial > 0 ? total_mass / flux_initial : 0.0;
  for (double m : mass) out.max_contrast = std::max(out.max_contrast, m / mean);
  auto above = [&](int j) { return mass[size_t(((j % bins) + bins) % bins)] > threshold * mean; };
  // start the scan at a column below the threshold, so no stretch wraps past the scan's end
  int start = -1;
  for (int j = 0; j < bins && start < 0; ++j)
    if (!above(j)) start = j;
  if (start < 0) return out;  // the whole box above: no condensation
  const double dx = cfg.lx / bins;
  for (int k = 1; k <= bins; ++k) {
    const int j0 = start + k;
    if (!above(j0) || above(j0 - 1)) continue;
    Condensation c;
    double xm = 0;
    int j = j0;
    for (; above(j); ++j) {
      const size_t b = size_t(j % bins);
      c.mass += mass[b];
      c.flux += flux[b];
      c.peak_rho = std::max(c.peak_rho, peak[b]);
      c.contrast = std::max(c.contrast, mass[b] / mean);
      xm += mass[b] * (j + 0.5) * dx;  // unwrapped across the period
    }
    c.width = (j - j0) * dx;
    c.x = std::fmod(xm / c.mass, cfg.lx);
    c.mass_to_flux = c.flux > 0 && ratio0 > 0 ? c.mass / c.flux / ratio0
                                               : std::numeric_limits<double>::infinity();
    out.condensations.push_back(c);
  }
  std::sort(out.condensations.begin(), out.condensations.end(),
            [](const Condensation& a, const Condensation& b) { return a.x < b.x; });
  if (out.condensations.size() >= 2) out.mean_spacing = cfg.lx / double(out.condensations.size());
  return out;
}

}  // namespace adl::sph2d
