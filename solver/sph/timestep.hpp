#pragma once
// Time step, eq. (27): dt = C_cour min over particles of [h/|v|, h/v_A,ion, h/a], each term
// kept so that the limiting one is known.
//  - paper: eq. (27) as printed, with the ion Alfven speed v_A = B / sqrt(mu0 rho_i). For the
//    paper's case it forces ~4.9e6 steps to t~ = 1 at N = 1000 (physics.md).
//  - diffusion: eq. (27) without the ion Alfven term (the ions carry no inertia, so that term
//    guards only the explicit diffusion of B), plus the explicit limit of the ambipolar
//    diffusion dt <= C h^2 / (2 D), D = B^2 / (mu0 gamma_AD rho_i rho_n), and h/c_ms with
//    the neutral magnetosonic speed c_ms = sqrt(a^2 + B^2/(mu0 rho_n)) (the neutrals carry the
//    Lorentz force through the drag).
#include <cstddef>
#include <limits>
#include <string>

namespace adl::sph {

//  - rkl2: the step is set by h/|v|, h/a and h/c_ms only; the ambipolar drift of the ions is
//    advanced over it by RKL2 super-time-stepping (solver/numerics/rkl2.hpp) in
//    s ~ sqrt(4 dt / dt_diff) stages, dt_diff = C h^2/(2D) (SphSolver::step).
//  - courant: eq. (27) without the ion Alfven term and WITHOUT the diffusion limit (h/|v|,
//    h/a, h/c_ms only), the explicit drift then steps past h^2/(2D): the hard case of issue 7
//    that shows why the diffusion limit matters. The solver detects the growing sawtooth of
//    B (stability.hpp) and stops with the cause.
//  - implicit: the hydrodynamic terms (the ions' full velocity in h/|v|); the drift is
//    linearised backward Euler over the step (implicit_drift.hpp), one banded solve a step.
enum class TimestepMode { Paper, Diffusion, Rkl2, Courant, Implicit };

struct TimestepTerms {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double velocity = kInf;      // h / |v|          (neutrals and ions)
  double alfven_ion = kInf;    // h / v_A,ion      (paper mode)
  double sound = kInf;         // h / a            (neutrals)
  double magnetosonic = kInf;  // h / c_ms         (diffusion mode)
  double diffusion = kInf;     // h^2 / (2 D)      (diffusion mode)
  bool paper_mode = false;     // magnetosonic is reported but limits only in diffusion mode
  // the smallest term and its name
  double smallest(std::string* name) const;
  // hydrodynamic limit (velocity, sound, magnetosonic) used by the initial relaxation and
  // by the rkl2 mode; name (optional) gets the limiting one
  double hydrodynamic(std::string* name = nullptr) const;
  void include(double& term, double value) {
    if (value < term) term = value;
  }
};

}  // namespace adl::sph
