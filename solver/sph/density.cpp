#include "solver/sph/density.hpp"

#include <algorithm>
#include <cmath>

#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"

namespace adl::sph {

SmoothingIteration density_and_smoothing_length(const std::vector<double>& z,
                                                const std::vector<double>& m,
                                                std::vector<double>& h, std::vector<double>& rho,
                                                double eta, double tolerance, int max_iterations) {
  const size_t n = z.size();
  rho.resize(n);
  SmoothingIteration it;
  std::vector<char> done(n, 0);
  for (it.iterations = 1; it.iterations <= max_iterations; ++it.iterations) {
    it.max_rel_change = 0.0;
    bool all = true;
    for (size_t a = 0; a < n; ++a) {
      if (done[a]) continue;
      const double ha = h[a];
      const double r = kKernelSupport * ha;
      double sum = 0.0, dsum = 0.0;
      // walk out from a's own index in the sorted array
      for (size_t b = a; b < n && z[b] - z[a] < r; ++b) {
        sum += m[b] * kernel(z[a] - z[b], ha);
        dsum += m[b] * kernel_dh(z[a] - z[b], ha);
      }
      for (size_t b = a; b-- > 0 && z[a] - z[b] < r;) {
        sum += m[b] * kernel(z[a] - z[b], ha);
        dsum += m[b] * kernel_dh(z[a] - z[b], ha);
      }
      rho[a] = sum;
      const double target = eta * m[a] / ha;
      const double f = sum - target;
      const double df = dsum + target / ha;
      // Newton where f is increasing; otherwise the fixed-point update h = eta m / rho
      double h_new = (df > 0.0) ? ha - f / df : (sum > 0.0 ? target * ha / sum : 2.0 * ha);
      h_new = std::clamp(h_new, 0.7 * ha, 1.5 * ha);  // keep Newton inside its basin
      const double change = std::abs(h_new - ha) / ha;
      it.max_rel_change = std::max(it.max_rel_change, change);
      h[a] = h_new;
      if (change < tolerance) {
        done[a] = 1;
      } else {
        all = false;
      }
    }
    if (all) {
      it.converged = true;
      break;
    }
  }
  if (it.iterations > max_iterations) it.iterations = max_iterations;
  // final density with the final h (consistent pair rho(h), h = eta m / rho to the tolerance)
  for (size_t a = 0; a < n; ++a) {
    const double r = kKernelSupport * h[a];
    double sum = 0.0;
    for (size_t b = a; b < n && z[b] - z[a] < r; ++b) sum += m[b] * kernel(z[a] - z[b], h[a]);
    for (size_t b = a; b-- > 0 && z[a] - z[b] < r;) sum += m[b] * kernel(z[a] - z[b], h[a]);
    rho[a] = sum;
  }
  return it;
}

void density_at(const std::vector<double>& x, const std::vector<double>& h_x,
                const std::vector<double>& z_src, const std::vector<double>& m_src,
                std::vector<double>& out) {
  out.resize(x.size());
  for (size_t k = 0; k < x.size(); ++k) {
    const auto [lo, hi] = range_within(z_src, x[k], kKernelSupport * h_x[k]);
    double sum = 0.0;
    for (size_t b = lo; b < hi; ++b) sum += m_src[b] * kernel(x[k] - z_src[b], h_x[k]);
    out[k] = sum;
  }
}

void interpolate_smoothing_length(const std::vector<double>& x, const std::vector<double>& z_src,
                                  const std::vector<double>& h_src, std::vector<double>& h_x) {
  h_x.resize(x.size());
  const size_t n = z_src.size();
  for (size_t k = 0; k < x.size(); ++k) {
    const size_t j = size_t(std::lower_bound(z_src.begin(), z_src.end(), x[k]) - z_src.begin());
    if (j == 0) {
      h_x[k] = h_src.front();
    } else if (j >= n) {
      h_x[k] = h_src.back();
    } else {
      const double f = (x[k] - z_src[j - 1]) / (z_src[j] - z_src[j - 1]);
      h_x[k] = h_src[j - 1] + f * (h_src[j] - h_src[j - 1]);
    }
  }
}

}  // namespace adl::sph
