#include "solver/core/units.hpp"

#include "solver/physics/layer.hpp"

namespace adl {

CodeUnits CodeUnits::from(double length_m, double time_s) {
  CodeUnits u{};
  u.length = length_m;
  u.time = time_s;
  u.mass = length_m * length_m * length_m / (si::G * time_s * time_s);
  u.density = u.mass / (length_m * length_m * length_m);
  u.velocity = length_m / time_s;
  u.B = std::sqrt(si::mu0 * u.density) * u.velocity;
  u.gamma_ad = length_m * length_m * length_m / (u.mass * time_s);
  return u;
}

TildeUnits TildeUnits::from(const LayerCase& c) {
  const double two_pi_G = 2.0 * si::pi * si::G;
  TildeUnits u{};
  u.sigma_inf = std::sqrt(c.rho0 * c.a * c.a * (1.0 + c.alpha0) / two_pi_G);
  u.length = c.a * c.a / (two_pi_G * u.sigma_inf);
  u.density = two_pi_G * u.sigma_inf * u.sigma_inf / (c.a * c.a);
  u.B = 2.0 * u.sigma_inf * std::sqrt(si::pi * si::mu0 * si::G);
  const double rate = (2.0 * std::sqrt(two_pi_G) / (c.gamma_ad * c.ion_c)) *
                      (two_pi_G * u.sigma_inf / c.a);  // eq. (15): t~ = rate * t
  u.time = 1.0 / rate;
  u.vd = c.a * std::sqrt(two_pi_G) / (c.gamma_ad * c.ion_c);
  u.velocity = u.length / u.time;
  u.eps_tilde = std::pow(c.a, 5) * c.ion_c_prime /
                (std::pow(two_pi_G, 2.5) * std::pow(u.sigma_inf, 5));
  u.z_inf = layer::z_inf(c.a, c.rho0, c.alpha0, si::G);
  u.dyn_time = c.a / (two_pi_G * u.sigma_inf);
  return u;
}

}  // namespace adl
