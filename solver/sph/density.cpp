#include "solver/sph/density.hpp"

#include <algorithm>
#include <cmath>

#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/sph/threads.hpp"

namespace adl::sph {

SmoothingIteration density_and_smoothing_length(const std::vector<double>& z,
                                                const std::vector<double>& m,
                                                std::vector<double>& h, std::vector<double>& rho,
                                                double eta, double tolerance, int max_iterations) {
  const size_t n = z.size();
  rho.resize(n);
  SmoothingIteration it;
  static thread_local std::vector<char> done_buffer;  // no allocation per call in the step loop
  done_buffer.assign(n, 0);
  char* const done = done_buffer.data();  // the calling thread's buffer, shared by the loop
  for (it.iterations = 1; it.iterations <= max_iterations; ++it.iterations) {
    double max_change = 0.0;
    bool all = true;
#pragma omp parallel for schedule(static) num_threads(particle_threads()) reduction(max : max_change) reduction(&& : all)
    for (size_t a = 0; a < n; ++a) {
      if (done[a]) continue;
      const double ha = h[a], inv_h = 1.0 / ha;
      const double r = kKernelSupport * ha;
      // sums of m w(q) and m (w + q dw/dq), q = |z_a - z_b| / h_a; the kernel's factors
      // (2/3)/h and -(2/3)/h^2 (kernel.hpp) are applied once below
      double sw = 0.0, swd = 0.0;
      const auto add = [&](size_t b) {
        const double q = std::abs(z[a] - z[b]) * inv_h;
        double w, dw;
        kernel_w_dw(q, w, dw);
        sw += m[b] * w;
        swd += m[b] * (w + q * dw);
      };
      // walk out from a's own index in the sorted array
      for (size_t b = a; b < n && z[b] - z[a] < r; ++b) add(b);
      for (size_t b = a; b-- > 0 && z[a] - z[b] < r;) add(b);
      const double sum = kKernelNorm1D * inv_h * sw;              // rho(h_a)
      const double dsum = -kKernelNorm1D * inv_h * inv_h * swd;   // d rho / dh
      rho[a] = sum;
      const double target = eta * m[a] * inv_h;
      const double f = sum - target;
      const double df = dsum + target * inv_h;
      // Newton where f is increasing; otherwise the fixed-point update h = eta m / rho
      double h_new = (df > 0.0) ? ha - f / df : (sum > 0.0 ? target * ha / sum : 2.0 * ha);
      h_new = std::clamp(h_new, 0.7 * ha, 1.5 * ha);  // keep Newton inside its basin
      const double change = std::abs(h_new - ha) * inv_h;
      max_change = std::max(max_change, change);
      if (change < tolerance) {
        done[a] = 1;  // h_a kept: rho[a] is the density at this h (rho h = eta m to tolerance)
      } else if (df > 0.0 && change * change < tolerance) {
        // Newton from within 1e-3: the new h is exact to O(change^2) < tolerance, and so is
        // rho linearised to it; no further pass over the neighbours is needed
        h[a] = h_new;
        rho[a] = sum + dsum * (h_new - ha);
        done[a] = 1;
      } else {
        h[a] = h_new;
        all = false;
      }
    }
    it.max_rel_change = max_change;
    if (all) {
      it.converged = true;
      break;
    }
  }
  if (it.iterations > max_iterations) it.iterations = max_iterations;
  return it;
}

void density_at(const std::vector<double>& x, const std::vector<double>& h_x,
                const std::vector<double>& z_src, const std::vector<double>& m_src,
                std::vector<double>& out) {
  out.resize(x.size());
#pragma omp parallel num_threads(particle_threads())
  {
    SortedWalker walk(z_src);  // one per thread: same ranges, walked from the thread's chunk
#pragma omp for schedule(static)
    for (size_t k = 0; k < x.size(); ++k) {
      const auto [lo, hi] = walk.range_within(x[k], kKernelSupport * h_x[k]);
      double sum = 0.0;
      for (size_t b = lo; b < hi; ++b) sum += m_src[b] * kernel(x[k] - z_src[b], h_x[k]);
      out[k] = sum;
    }
  }
}

void interpolate_smoothing_length(const std::vector<double>& x, const std::vector<double>& z_src,
                                  const std::vector<double>& h_src, std::vector<double>& h_x) {
  h_x.resize(x.size());
  const size_t n = z_src.size();
#pragma omp parallel num_threads(particle_threads())
  {
    SortedWalker walk(z_src);  // one per thread
#pragma omp for schedule(static)
    for (size_t k = 0; k < x.size(); ++k) {
      const size_t j = walk.lower_bound(x[k]);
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
}

}  // namespace adl::sph
