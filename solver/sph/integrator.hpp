#pragma once
// Time integrators of the two-fluid SPH.
//  - kdk (default, second order): the neutrals by kick-drift-kick leapfrog (velocity Verlet;
//    one force evaluation per step), the ions, whose velocity eq. (26) is a function of the
//    state (no inertia), by the variable-step second-order Adams-Bashforth rule.
//  - simple: the paper's "simple integration scheme", first order: v += a dt, z += v dt for
//    the neutrals (semi-implicit Euler), z += v dt for the ions (forward Euler).
#include <cstddef>
#include <vector>

namespace adl::sph {

enum class Integrator { Kdk, Simple };

inline void kick(std::vector<double>& v, const std::vector<double>& acc, double dt) {
  for (size_t k = 0; k < v.size(); ++k) v[k] += acc[k] * dt;
}
inline void drift(std::vector<double>& z, const std::vector<double>& v, double dt) {
  for (size_t k = 0; k < z.size(); ++k) z[k] += v[k] * dt;
}
// Variable-step Adams-Bashforth 2: z += dt [(1 + r/2) v - (r/2) v_prev], r = dt / dt_prev.
// dt_prev = 0 (first step) falls back to forward Euler.
inline void drift_ab2(std::vector<double>& z, const std::vector<double>& v,
                      const std::vector<double>& v_prev, double dt, double dt_prev) {
  if (dt_prev <= 0.0) return drift(z, v, dt);
  const double r = dt / dt_prev;
  for (size_t k = 0; k < z.size(); ++k)
    z[k] += dt * ((1.0 + 0.5 * r) * v[k] - 0.5 * r * v_prev[k]);
}

}  // namespace adl::sph
