#include "solver/core/norms.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace adl {

double interpolate_linear(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (x.empty() || x.size() != y.size()) throw std::invalid_argument("interpolate_linear: bad table");
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const size_t j = size_t(std::upper_bound(x.begin(), x.end(), xq) - x.begin());
  const double f = (xq - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + f * (y[j] - y[j - 1]);
}

ErrorNorms error_norms(const std::vector<double>& z, const std::vector<double>& f,
                       const std::vector<double>& z_ref, const std::vector<double>& f_ref,
                       const NormWindow& w) {
  if (z.size() != f.size()) throw std::invalid_argument("error_norms: z and f differ in length");
  const bool mirrored = !z_ref.empty() && z_ref.front() >= 0.0;
  auto ref_at = [&](double zq) {
    if (mirrored && zq < 0.0) {
      const double v = interpolate_linear(z_ref, f_ref, -zq);
      return w.parity == Parity::Symmetric ? v : -v;
    }
    return interpolate_linear(z_ref, f_ref, zq);
  };
  // Samples inside the window, sorted in z for the integral forms.
  std::vector<size_t> idx;
  for (size_t i = 0; i < z.size(); ++i)
    if (std::abs(z[i]) <= w.z_max) idx.push_back(i);
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return z[a] < z[b]; });
  ErrorNorms n;
  n.count = idx.size();
  if (idx.empty()) return n;
  std::vector<double> zs(idx.size()), e(idx.size()), r(idx.size());
  double peak = 0.0, sum1 = 0.0, sum2 = 0.0, worst = 0.0;
  for (size_t k = 0; k < idx.size(); ++k) {
    zs[k] = z[idx[k]];
    r[k] = ref_at(zs[k]);
    e[k] = f[idx[k]] - r[k];
    peak = std::max(peak, std::abs(r[k]));
    sum1 += std::abs(e[k]);
    sum2 += e[k] * e[k];
    worst = std::max(worst, std::abs(e[k]));
  }
  const double N = double(idx.size());
  const double scale = peak > 0.0 ? peak : 1.0;
  n.L1 = sum1 / (N * scale);
  n.L2 = std::sqrt(sum2 / N) / scale;
  n.Linf = worst / scale;
  double ie1 = 0, ir1 = 0, ie2 = 0, ir2 = 0;
  for (size_t k = 1; k < zs.size(); ++k) {
    const double h = 0.5 * (zs[k] - zs[k - 1]);
    ie1 += h * (std::abs(e[k]) + std::abs(e[k - 1]));
    ir1 += h * (std::abs(r[k]) + std::abs(r[k - 1]));
    ie2 += h * (e[k] * e[k] + e[k - 1] * e[k - 1]);
    ir2 += h * (r[k] * r[k] + r[k - 1] * r[k - 1]);
  }
  n.L1_rel = ir1 > 0 ? ie1 / ir1 : ie1;
  n.L2_rel = ir2 > 0 ? std::sqrt(ie2 / ir2) : std::sqrt(ie2);
  return n;
}

Parity field_parity(const std::string& column) {
  const std::string base = column.substr(0, column.find('_'));
  return (base == "vd" || base == "v") ? Parity::Antisymmetric : Parity::Symmetric;
}

const std::vector<std::string>& norm_names() {
  static const std::vector<std::string> names{"L1", "L2", "Linf", "L1_rel", "L2_rel"};
  return names;
}

double norm_value(const ErrorNorms& n, const std::string& name) {
  if (name == "L1") return n.L1;
  if (name == "L2") return n.L2;
  if (name == "Linf") return n.Linf;
  if (name == "L1_rel") return n.L1_rel;
  if (name == "L2_rel") return n.L2_rel;
  std::string allowed;
  for (const auto& k : norm_names()) allowed += (allowed.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown norm '" + name + "'; allowed: " + allowed);
}

}  // namespace adl
