#pragma once
// Second-order Runge-Kutta-Legendre super-time-stepping (RKL2; Meyer, Balsara & Aslam
// 2012, MNRAS 422, 2102, and 2014, JCP 257, 1501; as in Athena++). One step of length dt
// for du/dt = L(u) with a parabolic (diffusive) operator L is taken in s explicit stages,
// stable for dt <= dt_explicit (s^2 + s - 2) / 4, where dt_explicit is the forward-Euler
// limit of L (h^2 / 2D for diffusion). Cost: s evaluations of L instead of ~(s^2/4) steps.
#include <cmath>
#include <stdexcept>
#include <vector>

namespace adl::rkl2 {

// Smallest number of stages (>= 2) that makes dt stable.
inline int stages_for(double dt, double dt_explicit) {
  if (!(dt_explicit > 0.0)) throw std::invalid_argument("rkl2: explicit step must be positive");
  const double ratio = dt / dt_explicit;
  const int s = int(std::ceil(std::sqrt(4.0 * ratio + 2.25) - 0.5 - 1e-12));
  return s < 2 ? 2 : s;
}

// Largest stable step with s stages.
inline double max_step(int s, double dt_explicit) { return dt_explicit * (s * s + s - 2) / 4.0; }

struct Workspace {
  std::vector<double> y0, L0, y1, y2, Ly;  // u^n, L(u^n), Y_{j-1}, Y_{j-2}, L(Y_{j-1})
};

// Advances u by dt in s stages. L(y, out) writes the operator applied to y into out
// (same size); it must not keep references between calls.
template <class Operator>
void step(std::vector<double>& u, double dt, int s, Operator&& L, Workspace& w) {
  if (s < 2) throw std::invalid_argument("rkl2: needs at least 2 stages");
  const size_t n = u.size();
  for (auto* v : {&w.y0, &w.L0, &w.y1, &w.y2, &w.Ly}) v->resize(n);
  auto b = [](int j) { return j < 2 ? 1.0 / 3.0 : (j * j + j - 2.0) / (2.0 * j * (j + 1.0)); };
  const double w1 = 4.0 / (s * s + s - 2.0);
  w.y0 = u;
  L(w.y0, w.L0);
  // Stage 1: Y1 = Y0 + mu~_1 dt L(Y0), mu~_1 = w1 / 3.
  const double mu1 = w1 / 3.0;
  for (size_t i = 0; i < n; ++i) {
    w.y2[i] = w.y0[i];
    w.y1[i] = w.y0[i] + mu1 * dt * w.L0[i];
  }
  for (int j = 2; j <= s; ++j) {
    const double mu = (2.0 * j - 1.0) / j * b(j) / b(j - 1);
    const double nu = -(j - 1.0) / j * b(j) / b(j - 2);
    const double mu_t = mu * w1;
    const double gamma_t = -(1.0 - b(j - 1)) * mu_t;  // -a_{j-1} mu~_j
    L(w.y1, w.Ly);
    for (size_t i = 0; i < n; ++i) {
      const double yj = mu * w.y1[i] + nu * w.y2[i] + (1.0 - mu - nu) * w.y0[i] +
                        mu_t * dt * w.Ly[i] + gamma_t * dt * w.L0[i];
      w.y2[i] = w.y1[i];
      w.y1[i] = yj;
    }
  }
  u = w.y1;
}

}  // namespace adl::rkl2
