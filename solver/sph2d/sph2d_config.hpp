#pragma once
// Settings of the 2D two-fluid SPH layer (x, z), derived once from the parameter table.
// Layer units inside the module (physics2d.md): length z~ = a^2 / (2 pi G sigma_inf), density
// rho~, time t_dyn = tau t_AD (velocity a), B~ = B / (2 sigma_inf sqrt(pi mu0 G)). In them
//   dv/dt = -grad Phi - grad(rho + B^2) / rho,   laplacian Phi = 2 rho,
//   v_d = -tau grad(B^2) / (2 rho (rho^(1/2) + eps rho^(-2))),   dB/dt + div(B v_i) = 0,
// so t~ = tau t and v~ = v / tau (z~ per t_AD). Conversion at the interface: time().
#include <cstdint>

#include "solver/core/units.hpp"

namespace adl {
class Params;
}

namespace adl::sph2d {

enum class Perturbation { None, Mode, Noise };
enum class Parity { Even, Odd };
enum class ModeShape { Eigen, Uniform };
enum class DriftStep { Explicit, Implicit };

struct Sph2dConfig {
  long particles = 16384;  // ions + neutrals
  double alpha0 = 1.0;
  double tau = 0.156021;  // t_dyn / t_AD
  double eps = 0.0;       // eps~ of the drift denominator (eq. 19)
  double z_inf = 2.0;     // 1 + alpha0
  double lx = 24.0;       // period in x (z~)
  double z_edge = 6.0;    // the cut (z~)
  Perturbation perturbation = Perturbation::None;
  int mode = 1;
  Parity parity = Parity::Even;
  ModeShape mode_shape = ModeShape::Eigen;
  double amplitude = 1e-3;
  std::uint64_t seed = 1;
  int mesh_x = 128, mesh_z = 128;
  double eta = 1.2, courant = 0.3;
  double av_alpha = 1.0, av_beta = 2.0;
  double relax_time = 3.0;  // t_dyn
  bool drift = true, gravity = true;
  DriftStep drift_step = DriftStep::Implicit;
  int threads = 1;
  long max_steps = 10000000;
  TildeUnits tilde{};
  double k_mode() const;  // 2 pi mode / lx
  static Sph2dConfig from(const Params& p);
};

}  // namespace adl::sph2d
