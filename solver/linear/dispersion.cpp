// s(k) on a range of k, the marginal k (bisection) and the fastest growing k (golden
// section) of the sampled curve (docs/linear.md, "Dispersion").
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/linear/linear_layer.hpp"

namespace adl::linear {

namespace {

// Bisection on "Re s > floor" between an unstable k_lo and a stable k_hi.
double marginal_k(const LayerModel& m, Parity p, Flux f, double k_lo, double k_hi,
                  const LinearOptions& o) {
  while (k_hi - k_lo > 1e-6 * k_hi) {
    const double k = 0.5 * (k_lo + k_hi);
    (growth_rate(m, k, p, f, o) > o.growth_floor ? k_lo : k_hi) = k;
  }
  return 0.5 * (k_lo + k_hi);
}

// Golden-section search for the maximum of Re s in [a, b] down to 1e-3 b, then the vertex
// of the parabola through the last three points.
void fastest_k(const LayerModel& m, Parity p, Flux f, double a, double b, const LinearOptions& o,
               double& k_best, double& s_best) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a);
  double sc = growth_rate(m, c, p, f, o), sd = growth_rate(m, d, p, f, o);
  double x_old = a, s_old = growth_rate(m, a, p, f, o);  // the last point dropped
  while (b - a > 1e-3 * b) {
    if (sc > sd) {
      x_old = d, s_old = sd;
      b = d, d = c, sd = sc;
      c = b - r * (b - a);
      sc = growth_rate(m, c, p, f, o);
    } else {
      x_old = c, s_old = sc;
      a = c, c = d, sc = sd;
      d = a + r * (b - a);
      sd = growth_rate(m, d, p, f, o);
    }
  }
  // parabola through (c, sc), (d, sd), (x_old, s_old): its vertex, if it lies in [a, b]
  const double d1 = (sd - sc) / (d - c), d2 = (s_old - sd) / (x_old - d);
  const double curv = (d2 - d1) / (x_old - c);
  const double vertex = 0.5 * (c + d) - d1 / (2 * curv);
  k_best = sc > sd ? c : d;
  s_best = std::max(sc, sd);
  if (curv < 0 && vertex > a && vertex < b) {
    const double sv = growth_rate(m, vertex, p, f, o);
    if (sv >= s_best) k_best = vertex, s_best = sv;
  }
}

}  // namespace

Dispersion dispersion(const LayerModel& m, Parity parity, Flux flux, double k_min, double k_max,
                      int n, const LinearOptions& o) {
  if (!(k_min > 0) || !(k_max > k_min) || !std::isfinite(k_max))
    throw std::invalid_argument("k range " + std::to_string(k_min) + ":" + std::to_string(k_max) +
                                ": allowed is 0 < k_min < k_max");
  if (n < 3 || n > 10000)
    throw std::invalid_argument("n = " + std::to_string(n) + ": allowed is 3..10000 points");
  Dispersion d;
  for (int i = 0; i < n; ++i) {
    d.k.push_back(k_min + (k_max - k_min) * i / (n - 1));
    const std::complex<double> s = leading_eigenvalue(m, d.k.back(), parity, flux, o);
    d.s.push_back(s.real());
    d.frequency.push_back(s.imag());
  }
  int imax = 0;
  for (int i = 1; i < n; ++i)
    if (d.s[i] > d.s[imax]) imax = i;
  d.k_marginal = std::numeric_limits<double>::quiet_NaN();
  for (int i = imax; i + 1 < n; ++i)
    if (d.s[i] > o.growth_floor && d.s[i + 1] <= o.growth_floor) {
      d.k_marginal = marginal_k(m, parity, flux, d.k[i], d.k[i + 1], o);
      break;
    }
  d.k_fastest = d.k[imax], d.s_fastest = d.s[imax];
  if (imax > 0 && imax + 1 < n && d.s[imax] > o.growth_floor)
    fastest_k(m, parity, flux, d.k[imax - 1], d.k[imax + 1], o, d.k_fastest, d.s_fastest);
  return d;
}

}  // namespace adl::linear
