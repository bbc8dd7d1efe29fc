#include "solver/linear/layer_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace adl::linear {

LayerGrid make_grid(const LayerModel& m, const LinearOptions& o) {
  LayerGrid g;
  g.n = o.nz;
  const double L = o.stretch * m.z_inf();
  const double A = std::asinh(o.z_max * m.z_inf() / L);
  auto z = [&](double zeta) { return L * std::sinh(A * zeta); };
  for (int j = 0; j <= g.n; ++j) g.zf.push_back(z(double(j) / g.n));
  g.zf[g.n] = o.z_max * m.z_inf();
  for (int j = 0; j < g.n; ++j) {
    g.zc.push_back(z((j + 0.5) / g.n));
    g.dc.push_back(g.zf[j + 1] - g.zf[j]);
  }
  g.hf.push_back(2.0 * g.zc[0]);
  for (int j = 1; j < g.n; ++j) g.hf.push_back(g.zc[j] - g.zc[j - 1]);
  return g;
}

Equilibrium equilibrium(const LayerModel& m, double z) {
  const double zi = m.z_inf();
  const double sech = 1.0 / std::cosh(z / zi);
  Equilibrium e{};
  e.rho = sech * sech / (1.0 + m.alpha0);
  e.B = std::sqrt(m.alpha0 * e.rho);
  e.dlnrho = -2.0 / zi * std::tanh(z / zi);
  const double q = std::sqrt(e.rho) + m.eps / (e.rho * e.rho);
  const double dq = 0.5 / std::sqrt(e.rho) - 2.0 * m.eps / (e.rho * e.rho * e.rho);
  e.D = 1.0 / (2.0 * e.rho * q);
  e.dD = -(q + e.rho * dq) / (2.0 * e.rho * e.rho * q * q);  // d/drho of 1/(2 rho q)
  return e;
}

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}
}  // namespace

void check_inputs(const LayerModel& m, double k, const LinearOptions& o) {
  require(std::isfinite(k) && k > 0, "k = " + std::to_string(k) + ": allowed is k > 0 (1/z~)");
  require(o.nz >= 16 && o.nz <= 4000, "nz = " + std::to_string(o.nz) + ": allowed is 16..4000");
  require(std::isfinite(m.alpha0) && m.alpha0 >= 0 && m.alpha0 <= 100,
          "alpha0 = " + std::to_string(m.alpha0) + ": allowed is 0..100");
  require(std::isfinite(m.tau) && m.tau > 0, "tau = " + std::to_string(m.tau) + ": allowed is > 0");
  require(std::isfinite(m.eps) && m.eps >= 0, "eps = " + std::to_string(m.eps) + ": allowed is >= 0");
  require(std::isfinite(o.z_max) && o.z_max >= 2 && o.z_max <= 40,
          "z_max = " + std::to_string(o.z_max) + ": allowed is 2..40 (z_inf)");
  require(std::isfinite(o.stretch) && o.stretch > 0,
          "stretch = " + std::to_string(o.stretch) + ": allowed is > 0");
  require(std::isfinite(o.growth_floor) && o.growth_floor > 0,
          "growth_floor = " + std::to_string(o.growth_floor) + ": allowed is > 0");
}

}  // namespace adl::linear
