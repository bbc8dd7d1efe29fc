#include "solver/sph/ions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/sph/density.hpp"
#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/sph/threads.hpp"

namespace adl::sph {

int frozen_field(const std::vector<double>& z, const std::vector<double>& flux,
                 std::vector<double>& h, std::vector<double>& number, std::vector<double>& B,
                 double eta, double tolerance) {
  static thread_local std::vector<double> ones;
  ones.assign(z.size(), 1.0);
  const SmoothingIteration it =
      density_and_smoothing_length(z, ones, h, number, eta, tolerance);
  B.resize(z.size());
  for (size_t a = 0; a < z.size(); ++a) B[a] = flux[a] * number[a];
  return it.iterations;
}

void update_ion_masses(const std::vector<double>& z, const std::vector<double>& h,
                       const std::vector<double>& rho_i, std::vector<double>& mass,
                       std::vector<double>& rho_sum) {
  density_at(z, h, z, mass, rho_sum);
  for (size_t a = 0; a < z.size(); ++a) mass[a] *= rho_i[a] / rho_sum[a];  // eq. (22)
}

void neutral_density_and_velocity_at(const std::vector<double>& x, const std::vector<double>& h_x,
                                     const std::vector<double>& z_n, const std::vector<double>& m_n,
                                     const std::vector<double>& rho_n,
                                     const std::vector<double>& v_n, std::vector<double>& rho_out,
                                     std::vector<double>& v_out) {
  rho_out.resize(x.size());
  v_out.resize(x.size());
#pragma omp parallel num_threads(particle_threads())
  {
    SortedWalker walk(z_n);  // one per thread
#pragma omp for schedule(static)
    for (size_t k = 0; k < x.size(); ++k) {
      const auto [lo, hi] = walk.range_within(x[k], kKernelSupport * h_x[k]);
      double rho = 0.0, sum = 0.0, shepard = 0.0;
      for (size_t b = lo; b < hi; ++b) {
        const double W = kernel(x[k] - z_n[b], h_x[k]);
        rho += m_n[b] * W;
        const double w = m_n[b] / rho_n[b] * W;
        sum += w * v_n[b];
        shepard += w;
      }
      rho_out[k] = rho;
      v_out[k] = shepard > 0.0 ? sum / shepard : 0.0;
    }
  }
}

void drift_velocity(const std::vector<double>& z, const std::vector<double>& h,
                    const std::vector<double>& m, const std::vector<double>& rho_i,
                    const std::vector<double>& B, const std::vector<double>& v,
                    const std::vector<double>& rho_n, const DriftInputs& in,
                    std::vector<double>& vd) {
  const size_t n = z.size();
  static thread_local std::vector<double> mag, visc, norm;
  mag.assign(n, 0.0);   // the bracketed field sum of eq. (24) / (23), without prefactor
  visc.assign(n, 0.0);  // the viscosity sum
  norm.assign(n, 0.0);  // sum_b V_b (z_b - z_a) dW_ab/dz_a (1 for an exact gradient)
  const bool eq24 = in.formula == DriftFormula::Eq24;
  for_each_pair(z, h, [&](size_t a, size_t b, double dz) {
    const double grad = kernel_gradient_sym(dz, h[a], h[b]);  // dW_ab/dz_a = -dW_ab/dz_b
    const double Va = m[a] / rho_i[a], Vb = m[b] / rho_i[b];
    norm[a] -= Vb * dz * grad;  // (z_b - z_a) = -dz
    norm[b] -= Va * dz * grad;  // (z_a - z_b) dW_ba/dz_b = dz (-grad)
    const double pi_ab = monaghan_viscosity(dz, v[a] - v[b], 0.5 * (h[a] + h[b]),
                                            0.5 * (rho_i[a] + rho_i[b]), in.signal_speed,
                                            in.viscosity);
    if (eq24) {
      const double dB2 = B[b] * B[b] - B[a] * B[a];
      mag[a] += Vb * dB2 * grad;
      mag[b] += Va * dB2 * grad;  // (B_a^2 - B_b^2) dW_ba/dz_b = dB2 grad
      visc[a] += Vb * pi_ab * grad;
      visc[b] -= Va * pi_ab * grad;
    } else {
      mag[a] += Vb * B[b] * grad;
      mag[b] -= Va * B[a] * grad;
      visc[a] += m[b] * pi_ab * grad;
      visc[b] -= m[a] * pi_ab * grad;
    }
  });
  vd.resize(n);
  if (in.gradient_correction && eq24)  // eq. (23) has no difference to normalise
    for (size_t a = 0; a < n; ++a)
      if (norm[a] > 0.0) mag[a] /= norm[a];
  for (size_t a = 0; a < n; ++a) {
    double bracket;
    if (eq24) {
      bracket = -mag[a] / (2.0 * in.mu0 * rho_i[a]) - rho_i[a] * visc[a];
    } else {
      bracket = -B[a] * mag[a] / (in.mu0 * rho_i[a]) - visc[a];
    }
    vd[a] = bracket / (in.gamma_ad * rho_n[a]);
  }
}

void interpolate_from_nearest(const std::vector<double>& x, const std::vector<double>& z,
                              const std::vector<double>& f, int points,
                              std::vector<double>& out) {
  out.resize(x.size());
  const size_t n = z.size();
  const size_t k = std::min<size_t>(size_t(points), n);
#pragma omp parallel num_threads(particle_threads())
  {
    SortedWalker walk(z);  // one per thread
#pragma omp for schedule(static)
    for (size_t q = 0; q < x.size(); ++q) {
      // window of the k nearest: grow from the nearest index toward the closer side
      const size_t nearest = walk.nearest(x[q]);
      size_t lo = nearest, hi = lo + 1;
      while (hi - lo < k) {
        if (lo == 0) {
          ++hi;
        } else if (hi == n) {
          --lo;
        } else if (x[q] - z[lo - 1] <= z[hi] - x[q]) {
          --lo;
        } else {
          ++hi;
        }
      }
      // coincident ions would make the polynomial singular: fall back to fewer points
      int m = int(hi - lo);
      bool distinct = true;
      for (size_t i = lo + 1; i < hi; ++i)
        if (z[i] == z[i - 1]) distinct = false;
      if (!distinct) m = 1, lo = nearest;
      out[q] = m == 4 ? lagrange4(&z[lo], &f[lo], x[q]) : neville(&z[lo], &f[lo], m, x[q]);
    }
  }
}

}  // namespace adl::sph
