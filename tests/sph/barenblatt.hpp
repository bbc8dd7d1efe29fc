#pragma once
// The Barenblatt problem of the ambipolar term alone (tests/sph/test_sph_barenblatt.cpp):
// ions drifting through a uniform, fixed neutral background follow the porous-medium
// equation dB/dt = k d2(B^3)/dz2, k = 1 / (3 mu0 gamma rho_i rho_n) (physics.md), whose
// Barenblatt solution (time in units of 1/k) is
//   B(z, t) = t^{-1/4} (c - z^2 / (12 t^{1/2}))_+^{1/2}.
// mu0 = rho_i = rho_n = 1 and gamma = 1/3 make k = 1.
#include <cmath>
#include <vector>

#include "solver/sph/ions.hpp"

namespace barenblatt {

inline double exact(double z, double t, double c) {
  const double s = c - z * z / (12.0 * std::sqrt(t));
  return s > 0.0 ? std::pow(t, -0.25) * std::sqrt(s) : 0.0;
}

inline double front(double t, double c) { return std::sqrt(12.0 * c * std::sqrt(t)); }

// n equal-flux ions at time t0 (cumulative flux of the semi-ellipse inverted by bisection),
// h = eta x the spacing, masses rho_i h / eta.
struct Ions {
  std::vector<double> z, flux, h, mass, rho_i, rho_n;
};

inline Ions initial(int n, double t0, double c, double eta, double rho_i0, double rho_n0) {
  const double zf = front(t0, c);
  const double total = std::pow(t0, -0.25) * std::sqrt(c) * zf * M_PI / 2.0;
  Ions s;
  s.z.resize(size_t(n));
  s.flux.assign(size_t(n), total / n);
  for (int k = 0; k < n; ++k) {
    const double target = (k + 0.5) / n;
    double lo = -1.0, hi = 1.0;
    for (int it = 0; it < 80; ++it) {
      const double u = 0.5 * (lo + hi);
      const double F = (u * std::sqrt(1.0 - u * u) + std::asin(u) + M_PI / 2.0) / M_PI;
      (F < target ? lo : hi) = u;
    }
    s.z[size_t(k)] = 0.5 * (lo + hi) * zf;
  }
  s.h.resize(size_t(n));
  s.mass.resize(size_t(n));
  for (int k = 0; k < n; ++k) {
    const size_t u = size_t(k);
    s.h[u] = eta * (k + 1 < n ? s.z[u + 1] - s.z[u] : s.z[u] - s.z[u - 1]);
    s.mass[u] = rho_i0 * s.h[u] / eta;
  }
  s.rho_i.assign(size_t(n), rho_i0);
  s.rho_n.assign(size_t(n), rho_n0);
  return s;
}

}  // namespace barenblatt
