#pragma once
// Linear theory of the self-gravitating magnetised layer for perturbations along it
// (docs/linear.md): f(z) exp(i k x + s t) about the equilibrium (tilde units of
// physics2d.md; z in z~, t in t_AD)
//   rho0 = sech^2(z/z_inf)/(1 + alpha0),  B0^2 = alpha0 rho0,  z_inf = 1 + alpha0,
// with the field along y (no tension), isothermal neutrals, self-gravity isolated in z
// (exact Green's function), frozen flux or with the ambipolar drift. Even (sausage:
// drho even in z) and odd (kink) modes. The eigenproblem is first order in s, solved
// dense (Eigen) on a stretched staggered grid 0 <= z <= Z.
#include <complex>
#include <vector>

#include "solver/core/params.hpp"

namespace adl::linear {

enum class Parity { Even, Odd };
enum class Flux { Frozen, Drift };

struct LayerModel {
  double alpha0 = 1;      // magnetic-to-gas pressure ratio B0^2 / rho0 (1)
  double tau = 0.156021;  // t_dyn / t_AD: tau^2 multiplies the neutrals' inertia
  double eps = 0;         // eps~ of the ion law rho_i ~ rho^(1/2) + eps rho^(-2)
  double z_inf() const { return 1.0 + alpha0; }
  // alpha0 from the table, tau = dyn_time / time and eps = eps_tilde from TildeUnits.
  static LayerModel from(const Params& p);
};

struct LinearOptions {
  int nz = 200;              // cells in 0 <= z <= Z (>= 16)
  double z_max = 10;         // Z in units of z_inf: the lid (w = 0) where rho0 ~ 4e^-20
  double stretch = 1;        // grid map z = L sinh(A zeta), L = stretch z_inf, zeta uniform
  bool background_drift = true;  // Drift: keep the terms in the background drift v_d0
  double growth_floor = 1e-5;    // Re s (1/t~) above which a mode counts as unstable
};

struct Mode {
  double growth_rate;  // Re s, 1/t~
  double frequency;    // Im s (>= 0 of the pair), 1/t~
  std::vector<double> z, drho;  // eigenfunction at the cell centres, z~ >= 0; max|drho| = 1
};

// The eigenvalue with the largest Re s at this k (1/z~). Throws std::invalid_argument for
// k <= 0 or not finite, nz < 16, a bad model or bad options.
Mode fastest_mode(const LayerModel& m, double k, Parity parity, Flux flux,
                  const LinearOptions& o = {});
// s of that mode (Im s >= 0 of a pair) without the eigenfunction.
std::complex<double> leading_eigenvalue(const LayerModel& m, double k, Parity parity, Flux flux,
                                        const LinearOptions& o = {});
// Re s only: the dispersion's and the refinements' evaluation.
double growth_rate(const LayerModel& m, double k, Parity parity, Flux flux,
                   const LinearOptions& o = {});

struct Dispersion {
  std::vector<double> k, s;  // k (1/z~) from k_min to k_max, n points; s = Re s (1/t~)
  std::vector<double> frequency;  // Im s (1/t~) of the same mode at each k
  double k_marginal;  // where Re s falls to growth_floor above the unstable band, refined
                      // by bisection; NaN if Re s does not cross it in [k_min, k_max]
  double k_fastest, s_fastest;  // the maximum of Re s, refined by golden section
};
Dispersion dispersion(const LayerModel& m, Parity parity, Flux flux, double k_min, double k_max,
                      int n, const LinearOptions& o = {});

}  // namespace adl::linear
