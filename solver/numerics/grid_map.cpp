#include "solver/numerics/grid_map.hpp"

#include <cmath>

namespace adl {
namespace {
double log_cosh(double u) {
  const double a = std::abs(u);
  return a + std::log1p(std::exp(-2.0 * a)) - std::log(2.0);
}
}  // namespace

GridMap::GridMap(double x_max) {
  x_max_ = x_max;
  if (x_max <= kFineEdge) {  // all fine: uniform
    A_ = x_max, r_ = 1.0;
    return;
  }
  A_ = kFineEdge / kFineFraction;
  const double G = 0.5 + 0.5 * kBlendWidth *
                             (log_cosh((1.0 - kFineFraction) / kBlendWidth) -
                              log_cosh(kFineFraction / kBlendWidth));
  r_ = 1.0 + (x_max / A_ - 1.0) / G;
  if (r_ < 1.0) A_ = x_max, r_ = 1.0;
}

double GridMap::x(double xi) const {
  if (r_ == 1.0) return A_ * xi;
  const double w = kBlendWidth, f = kFineFraction;
  return A_ * (xi + (r_ - 1.0) * (0.5 * xi + 0.5 * w * (log_cosh((xi - f) / w) - log_cosh(f / w))));
}

double GridMap::dx_dxi(double xi) const {
  if (r_ == 1.0) return A_;
  return A_ * (1.0 + (r_ - 1.0) * 0.5 * (1.0 + std::tanh((xi - kFineFraction) / kBlendWidth)));
}

}  // namespace adl
