#pragma once
// Linearly implicit ion drift (sph_timestep=implicit).
// The ions move at dz/dt = f(z) = v_n + v_d(z) (eq. 26), v_d from eq. (24) or (23) with
// B = Phi n frozen into them (n the ions' SPH number density): the ambipolar drift is a
// nonlinear diffusion of B (physics.md eq. 4), stiff at the inter-ion scale. A step is the
// variable-step second-order semi-implicit BDF (SBDF2; Ascher, Ruuth & Wetton 1995, SIAM J.
// Numer. Anal. 32, 797; Wang & Ruuth 2008 for variable steps), with J dz implicit and the
// rest f - J z extrapolated, omega = dt / dt_prev:
//   ((1+2w)/(1+w) I - dt J) dz = w^2/(1+w) dz_prev + dt [(1+w) f - w f_prev] - w dt J dz_prev,
// and linearised backward Euler (I - dt J) dz = dt f where there is no previous step. Both
// are consistent for any J; J has to hold the stiff part for stability. It is the drift's
// Jacobian with the volumes V_b = m_b/rho_i,b, rho_i and rho_n held:
//   dn_a = (1/Omega_a) sum_b dW(z_a - z_b, h_a)/dz_a (dz_a - dz_b),  Omega_a = 1 + h_a/n_a dn_a/dh
//   (n_a h_a = eta held: the grad-h factor), dB_a = Phi_a dn_a; dv_d from dB, from the kernel
//   gradients' own change (their motion, d2W/dz2 (dz_a - dz_b), and their h through dn) and
//   through the gradient-correction norm.
// Exact to round-off against finite differences of the SPH drift with the masses held
// (tests/sph/test_sph_implicit.cpp). What is left out (dV_b through eq. 22, d rho_n/dz)
// varies on the layer's scale inside the cloud, not at the neutral edge.
// J is banded (the ions are sorted; half-width = two kernel supports in ion indices), so
// c I - dt J is factored by banded LU (solver/numerics/banded_lu.hpp), O(N w^2).
#include <cstdint>
#include <vector>

#include "solver/numerics/banded_lu.hpp"
#include "solver/sph/ions.hpp"

namespace adl::sph {

// dz_k = weight[0] dz_source[0] + weight[1] dz_source[1]: an ion whose position is set from
// others (a boundary ion: {edge, edge}, {1, 0} moving rigidly with the edge ion, or {edge,
// inner}, {1 + j, -j} at the edge pair's spacing); {k, k}, {1, 0} for an ion of its own
struct PositionMap {
  long source[2];
  double weight[2];
};

struct ImplicitDriftState {
  const std::vector<double>* z;       // sorted ion positions
  const std::vector<double>* h;       // ion smoothing lengths (n_a h_a = eta)
  const std::vector<double>* flux;    // Phi per ion (B = Phi n)
  const std::vector<double>* B;       // frozen field
  const std::vector<double>* mass;    // ion masses (eq. 22)
  const std::vector<double>* rho_i;   // ion density (eq. 2)
  const std::vector<double>* rho_n;   // neutral density at the ions
  const std::vector<std::uint8_t>* active;  // 1: the ion drifts (cloud ions); 0: held
  // dB_k = field_factor_k dn_{field_source_k}: Phi_k and k for an ion whose field is its own
  // Phi n; for a boundary ion that copies the edge ion's field, the edge ion and its Phi (x
  // the scaling); 0 where the field does not follow the ions. Null: every ion its own.
  const std::vector<long>* field_source = nullptr;
  const std::vector<double>* field_factor = nullptr;
  const std::vector<PositionMap>* position_map = nullptr;  // null: every ion its own
};

class ImplicitDrift {
 public:
  // Assembles J about the state. Rows and columns of held ions are zero (their displacement
  // is explicit).
  void assemble(const ImplicitDriftState& s, const DriftInputs& in);
  // out = J x (after assemble)
  void multiply(const std::vector<double>& x, std::vector<double>& out) const;
  // Solves (c I - dt J) x = rhs in place (after assemble). Returns false when a pivot
  // vanishes (the step is too long for the linearisation; the caller shortens it).
  bool solve(double c, double dt, std::vector<double>& rhs);  // factor + solve_factored
  bool factor(double c, double dt);                          // c I - dt J, banded LU
  bool solve_factored(std::vector<double>& rhs) const;       // with the last factor()
  // One step as above: omega > 0 SBDF2 with f_prev and dz_prev of the last step, omega = 0
  // backward Euler; f the rate at the state (v of the drifting ions, v_n of the rest); dz gets
  // the displacement. reuse > 1: J (and its factors) kept for up to `reuse` steps; the caller
  // calls invalidate() when the ions change (number, order, which drift). False: a vanishing
  // pivot (shorten the step).
  // history (optional, per ion): 0 where f_prev is no history of the ion's rate (a
  // neighbour left or changed its kind since the last step): that row takes the linearised
  // BDF2 form, f_prev = f - J dz_prev.
  bool step(const ImplicitDriftState& s, const DriftInputs& in, double dt, double omega,
            const std::vector<double>& f, const std::vector<double>& f_prev,
            const std::vector<double>& dz_prev, std::vector<double>& dz, int reuse = 1,
            const std::vector<std::uint8_t>* history = nullptr);
  void invalidate();  // the next step assembles J afresh
  // whether the next step(..., reuse) on n ions assembles J (and so reads the state's maps)
  bool will_assemble(size_t n, int reuse) const {
    return reuse <= 1 || !factored_ || n != n_ || uses_ >= reuse;
  }
  // the kept J and its factorisation's c, dt and age, for a bit-identical restart (empty:
  // none kept); restore() refactors and returns false on a malformed array
  std::vector<double> saved() const;
  bool restore(const std::vector<double>& state);
  int half_width() const { return w_; }  // of the last system (diagnostics, tests)

  // J (dense, row-major n x n) of the last solve: for tests at small n only
  std::vector<double> jacobian_dense() const;

 private:
  // band matrices, row a holding columns a - w .. a + w at a (2w + 1) + (c - a + w)
  std::vector<double> dn_, dv_, jac_;  // dn/dz, dv_d/dB, J
  adl::BandedMatrix sys_;              // c I - dt J, factored
  std::vector<double> norm_, mag_, inv_h_;   // per-ion sums of the drift, 1/h
  std::vector<double> jdz_;                  // J dz_prev
  std::vector<double> hfac_;                 // dh_a per unit of (row a of dn_) dz
  std::vector<long> lo_n_, hi_n_, lo_v_, hi_v_;  // neighbour extents of the rows of dn_, dv_
  std::vector<long> clo_n_, chi_n_;              // column extents of dn_'s rows
  std::vector<long> first_, last_;               // column extents of J's rows
  int wn_ = 0, wv_ = 0, w_ = 0;
  size_t n_ = 0;
  bool factored_ = false;                         // sys_ holds the factors of ...
  double factor_diagonal_ = 1.0, factor_dt_ = 0.0;  // ... factor_diagonal_ I - factor_dt_ J
  int uses_ = 0;                                  // steps on the current J
};

}  // namespace adl::sph
