#include "solver/sph2d/growth_fit.hpp"

#include <cmath>
#include <stdexcept>

namespace adl::sph2d {
namespace {

// Least squares of y = c + g(t) with c free: returns (c, rms).
template <class G>
std::pair<double, double> offset_fit(const std::vector<double>& t, const std::vector<double>& a,
                                     double t_start, G&& g, size_t* n_out) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_start) sum += std::log(a[i]) - g(t[i]), ++n;
  if (n < 3) throw std::invalid_argument("growth fit: fewer than 3 samples after t_start");
  const double c = sum / double(n);
  double r2 = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_start) {
      const double r = std::log(a[i]) - g(t[i]) - c;
      r2 += r * r;
    }
  *n_out = n;
  return {c, std::sqrt(r2 / double(n))};
}

void check(const std::vector<double>& t, const std::vector<double>& a) {
  if (t.size() != a.size()) throw std::invalid_argument("growth fit: t and A differ in length");
  for (double v : a)
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument("growth fit: an amplitude is not positive and finite");
}

}  // namespace

GrowthFit fit_exponential(const std::vector<double>& t, const std::vector<double>& a,
                          double t_start) {
  check(t, a);
  double st = 0, sy = 0, stt = 0, sty = 0;
  size_t n = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_start) continue;
    const double y = std::log(a[i]);
    st += t[i], sy += y, stt += t[i] * t[i], sty += t[i] * y, ++n;
  }
  if (n < 3) throw std::invalid_argument("growth fit: fewer than 3 samples after t_start");
  GrowthFit f;
  f.s = (double(n) * sty - st * sy) / (double(n) * stt - st * st);
  const double c = (sy - f.s * st) / double(n);
  f.amplitude0 = std::exp(c);
  double r2 = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_start) {
      const double r = std::log(a[i]) - c - f.s * t[i];
      r2 += r * r;
    }
  f.rms_residual = std::sqrt(r2 / double(n));
  f.points = n;
  return f;
}

GrowthFit fit_cosh(const std::vector<double>& t, const std::vector<double>& a, double t_start,
                   double s_max) {
  check(t, a);
  auto residual = [&](double s, double* c, size_t* n) {
    const auto [cc, rms] = offset_fit(t, a, t_start, [s](double x) { return std::log(std::cosh(s * x)); }, n);
    if (c) *c = cc;
    return rms;
  };
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = s_max;
  size_t n = 0;
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = residual(x1, nullptr, &n), f2 = residual(x2, nullptr, &n);
  for (int it = 0; it < 200 && hi - lo > 1e-12 * s_max; ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = residual(x1, nullptr, &n);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = residual(x2, nullptr, &n);
    }
  }
  GrowthFit f;
  f.s = 0.5 * (lo + hi);
  double c = 0;
  f.rms_residual = residual(f.s, &c, &n);
  f.amplitude0 = std::exp(c);
  f.points = n;
  return f;
}

}  // namespace adl::sph2d
