// The ambipolar drift's part of the linearised induction equation (docs/linear.md, eq. L6):
//   s b ⊃ -2 k^2 D0 B0^2 b - (1/B0) d/dz F,
//   F = B0 dv_dz + dB v_d0,  dv_dz = -D0 d/dz(2 alpha0 rho0 b) - D'(rho0) drho (B0^2)',
//   v_d0 = -D0 (B0^2)'   (the background drift, frozen at t~ = 0).
// With background_drift = false the two terms in (B0^2)' are dropped.
#include <cmath>
#include <utility>
#include <vector>

#include "solver/linear/layer_operator.hpp"

namespace adl::linear {

namespace {

using Terms = std::vector<std::pair<int, double>>;  // (unknown, coefficient) of F at a face

int mirrored(int j) { return j < 0 ? 0 : j; }
double parity_sign(int j, Parity p) { return j < 0 && p == Parity::Odd ? -1.0 : 1.0; }

// F at an inner face f (0..n-1): centred, with the mirror cell at f = 0.
Terms inner_face_flux(const LayerModel& m, const LayerGrid& g, const Layout& l, Parity parity,
                      int f, bool background) {
  const double a = m.alpha0;
  const Equilibrium e = equilibrium(m, g.zf[f]);
  const int lo = f - 1, hi = f;
  const double rho_lo = equilibrium(m, g.zc[mirrored(lo)]).rho;
  const double rho_hi = equilibrium(m, g.zc[hi]).rho;
  const double diff = -e.B * e.D * 2 * a / g.hf[f];  // -B0 D0 d/dz(2 alpha0 rho0 b)
  Terms t{{l.b(hi), diff * rho_hi}, {l.b(mirrored(lo)), -diff * rho_lo * parity_sign(lo, parity)}};
  if (!background) return t;
  const double zlo = f == 0 ? -g.zc[0] : g.zc[lo];
  const double wt = (g.zf[f] - zlo) / (g.zc[hi] - zlo);  // interpolation to the face
  const double drho_coef = -e.B * e.dD * e.rho * a * e.rho * e.dlnrho;  // -B0 D' rho0 r (B0^2)'
  const double vd0 = -e.D * a * e.rho * e.dlnrho;
  for (auto [j, w] : {std::pair{lo, 1.0 - wt}, std::pair{hi, wt}}) {
    const double s = parity_sign(j, parity) * w;
    t.emplace_back(l.r(mirrored(j)), drho_coef * s);
    t.emplace_back(l.b(mirrored(j)), e.B * vd0 * s);
  }
  return t;
}

// F at the lid: no perturbed diffusion through it, the background drift's terms upwind
// (v_d0 points out of the layer) from the last cell.
Terms lid_flux(const LayerModel& m, const LayerGrid& g, const Layout& l, bool background) {
  if (!background) return {};
  const double a = m.alpha0;
  const Equilibrium e = equilibrium(m, g.zf[g.n]);
  const int j = g.n - 1;
  return {{l.r(j), -e.B * e.dD * e.rho * a * e.rho * e.dlnrho},
          {l.b(j), e.B * (-e.D * a * e.rho * e.dlnrho)}};
}

}  // namespace

void add_drift_rows(Eigen::MatrixXd& C, const LayerModel& m, const LayerGrid& g, double k,
                    const Layout& l, Parity parity, const LinearOptions& o) {
  for (int j = 0; j < g.n; ++j) {
    const Equilibrium c = equilibrium(m, g.zc[j]);
    C(l.b(j), l.b(j)) -= 2 * k * k * c.D * m.alpha0 * c.rho;  // x-diffusion: 2 k^2 D0 B0^2
  }
  for (int f = 0; f <= g.n; ++f) {
    const Terms t = f < g.n ? inner_face_flux(m, g, l, parity, f, o.background_drift)
                            : lid_flux(m, g, l, o.background_drift);
    // -(F_{j+1} - F_j) / (dz_j B0_j): face f closes cell f-1 and opens cell f
    for (int j : {f - 1, f}) {
      if (j < 0 || j >= g.n) continue;
      const double sgn = j == f ? 1.0 : -1.0;
      const double scale = sgn / (g.dc[j] * equilibrium(m, g.zc[j]).B);
      for (auto [col, coef] : t) C(l.b(j), col) += scale * coef;
    }
  }
}

}  // namespace adl::linear
