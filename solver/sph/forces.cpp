#include "solver/sph/forces.hpp"

#include <algorithm>
#include <cmath>

#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/core/units.hpp"

namespace adl::sph {

double monaghan_viscosity(double dz, double dv, double h_mean, double rho_mean, double c,
                          const Viscosity& visc) {
  const double vz = dv * dz;
  if (vz >= 0.0) return 0.0;
  const double mu = h_mean * vz / (dz * dz + 0.01 * h_mean * h_mean);
  return (-visc.alpha * c * mu + visc.beta * mu * mu) / rho_mean;
}

double pressure_acceleration(const std::vector<double>& z, const std::vector<double>& v,
                             const std::vector<double>& m, const std::vector<double>& h,
                             const std::vector<double>& rho, double a, const Viscosity& visc,
                             std::vector<double>& acc) {
  const size_t n = z.size();
  acc.assign(n, 0.0);
  const double a2 = a * a;
  double vsig = a;
  for_each_pair(z, h, [&](size_t i, size_t j, double dz) {
    const double grad = kernel_gradient_sym(dz, h[i], h[j]);
    const double dv = v[i] - v[j];
    const double h_mean = 0.5 * (h[i] + h[j]);
    const double pi_ij = monaghan_viscosity(dz, dv, h_mean, 0.5 * (rho[i] + rho[j]), a, visc);
    if (pi_ij > 0.0) {
      const double mu = std::abs(h_mean * dv * dz / (dz * dz + 0.01 * h_mean * h_mean));
      vsig = std::max(vsig, a + mu);
    }
    const double term = a2 / rho[i] + a2 / rho[j] + pi_ij;  // p/rho^2 = a^2/rho
    acc[i] -= m[j] * term * grad;
    acc[j] += m[i] * term * grad;
  });
  return vsig;
}

void correct_pressure_of(const std::vector<std::uint8_t>& given, const std::vector<double>& z,
                         const std::vector<double>& m, const std::vector<double>& h,
                         const std::vector<double>& rho, double a,
                         const std::vector<double>& p_over_rho2, std::vector<double>& acc) {
  const double a2 = a * a;
  const double reach = kKernelSupport * *std::max_element(h.begin(), h.end());
  const long n = long(z.size());
  for (long k = 0; k < n; ++k) {
    if (!given[size_t(k)]) continue;
    const double excess = p_over_rho2[size_t(k)] - a2 / rho[size_t(k)];
    for (const long step : {-1L, 1L}) {  // sorted: walk away from k until beyond any support
      for (long i = k + step; i >= 0 && i < n && std::abs(z[size_t(i)] - z[size_t(k)]) < reach;
           i += step) {
        const double dz = z[size_t(i)] - z[size_t(k)];
        if (given[size_t(i)] || std::abs(dz) >= kKernelSupport * std::max(h[size_t(i)], h[size_t(k)]))
          continue;
        acc[size_t(i)] -= m[size_t(k)] * excess * kernel_gradient_sym(dz, h[size_t(i)], h[size_t(k)]);
      }
    }
  }
}

void layer_gravity(const std::vector<double>& z, const std::vector<double>& m, double G,
                   std::vector<double>& acc, std::vector<double>& sigma) {
  const size_t n = z.size();
  acc.resize(n);
  sigma.resize(n);
  const size_t mid = size_t(std::lower_bound(z.begin(), z.end(), 0.0) - z.begin());
  double s = 0.0;
  for (size_t k = mid; k < n; ++k) {  // z >= 0, outward
    sigma[k] = s + 0.5 * m[k];
    s += m[k];
  }
  s = 0.0;
  for (size_t k = mid; k-- > 0;) {  // z < 0, outward
    sigma[k] = s + 0.5 * m[k];
    s += m[k];
  }
  const double four_pi_G = 4.0 * si::pi * G;
  for (size_t k = 0; k < n; ++k)
    acc[k] = (z[k] > 0.0 ? -1.0 : (z[k] < 0.0 ? 1.0 : 0.0)) * four_pi_G * sigma[k];
}

}  // namespace adl::sph
