#include "solver/sph/implicit_drift.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"

namespace adl::sph {
namespace {
// a row pointer shifted so that row[c] is the entry of column c (band row a, half-width w)
inline double* band_row(std::vector<double>& m, long w, long a) {
  return m.data() + size_t(a) * size_t(2 * w + 1) + w - a;
}
inline const double* band_row(const std::vector<double>& m, long w, long a) {
  return m.data() + size_t(a) * size_t(2 * w + 1) + w - a;
}
// kernel_gradient_sym(dz, h_a, h_b) from 1/h_a, 1/h_b, with the dimensionless dw/dq of both
// (q = |dz| / h) for the terms that differentiate it further
inline double pair_gradient(double dz, double ia, double ib, double& dwa, double& dwb) {
  double w;
  kernel_w_dw(std::abs(dz) * ia, w, dwa);
  kernel_w_dw(std::abs(dz) * ib, w, dwb);
  const double g = 0.5 * kKernelNorm1D * (dwa * ia * ia + dwb * ib * ib);
  return dz < 0.0 ? -g : g;
}
}  // namespace

void ImplicitDrift::assemble(const ImplicitDriftState& s, const DriftInputs& in) {
  const std::vector<double>& z = *s.z;
  const std::vector<double>& h = *s.h;
  const std::vector<double>& B = *s.B;
  const std::vector<double>& m = *s.mass;
  const std::vector<double>& rho_i = *s.rho_i;
  const std::vector<std::uint8_t>& active = *s.active;
  const long n = long(z.size());
  n_ = size_t(n);
  if (n == 0) return;
  if (std::none_of(active.begin(), active.end(), [](std::uint8_t x) { return x != 0; })) {
    w_ = wn_ = wv_ = 0;  // nothing drifts: J = 0
    jac_.assign(n_, 0.0);
    first_.resize(n_), last_.resize(n_);
    for (long a = 0; a < n; ++a) first_[size_t(a)] = last_[size_t(a)] = a;
    return;
  }
  const bool eq24 = in.formula == DriftFormula::Eq24;

  // column extents of each row: the gather support of n_a, the pair set of the drift
  lo_n_.resize(n_), hi_n_.resize(n_), lo_v_.resize(n_), hi_v_.resize(n_);
  clo_n_.resize(n_), chi_n_.resize(n_);
  const auto map_of = [&](long b) {
    return s.position_map ? (*s.position_map)[size_t(b)] : PositionMap{{b, b}, {1.0, 0.0}};
  };
  inv_h_.resize(n_);
  long wn = 0, wv = 0;
  for (long a = 0; a < n; ++a) {
    inv_h_[size_t(a)] = 1.0 / h[size_t(a)];
    const double r = kKernelSupport * h[size_t(a)];
    long hi = a, lo = a;
    while (hi + 1 < n && z[size_t(hi + 1)] - z[size_t(a)] < r) ++hi;
    while (lo > 0 && z[size_t(a)] - z[size_t(lo - 1)] < r) --lo;
    lo_n_[size_t(a)] = lo, hi_n_[size_t(a)] = hi;
    lo_v_[size_t(a)] = lo, hi_v_[size_t(a)] = hi;  // the pairs include the gather set
    long cl = a, ch = a;  // the columns the neighbours' displacements map to
    for (long b = lo; b <= hi; ++b) {
      const PositionMap pm = map_of(b);
      for (int i = 0; i < 2; ++i)
        if (pm.weight[i] != 0.0) cl = std::min(cl, pm.source[i]), ch = std::max(ch, pm.source[i]);
    }
    clo_n_[size_t(a)] = cl, chi_n_[size_t(a)] = ch;
    wn = std::max(wn, std::max(ch - a, a - cl));
  }
  for_each_pair(z, h, [&](size_t a, size_t b, double) {  // a < b
    lo_v_[b] = std::min(lo_v_[b], long(a));
    hi_v_[a] = std::max(hi_v_[a], long(b));
  });
  for (long a = 0; a < n; ++a)
    wv = std::max(wv, std::max(hi_v_[size_t(a)] - a, a - lo_v_[size_t(a)]));
  wn_ = int(wn), wv_ = int(wv);

  // dn/dz: the number density's response, grad-h factor included; held ions' columns zero
  dn_.assign(n_ * size_t(2 * wn + 1), 0.0);
  hfac_.resize(n_);
  for (long a = 0; a < n; ++a) {
    const double ih = inv_h_[size_t(a)], za = z[size_t(a)];
    double* row = band_row(dn_, wn, a);
    double sw = 1.0, swd = 1.0, diag = 0.0;  // sums of w and w + q dw/dq (self: w(0) = 1)
    const auto add = [&](long b, double value) {  // into the columns b's displacement follows
      const PositionMap pm = map_of(b);
      for (int i = 0; i < 2; ++i)
        if (pm.weight[i] != 0.0 && active[size_t(pm.source[i])])
          row[pm.source[i]] += value * pm.weight[i];
    };
    for (long b = lo_n_[size_t(a)]; b <= hi_n_[size_t(a)]; ++b) {
      if (b == a) continue;
      const double dz = za - z[size_t(b)];
      double w, dw;
      const double q = std::abs(dz) * ih;
      kernel_w_dw(q, w, dw);
      const double g = dz >= 0.0 ? dw : -dw;  // h^2/(2/3) dW(z_a - z_b, h_a)/dz_a
      sw += w, swd += w + q * dw;
      add(b, -g);
      diag += g;
    }
    add(a, diag);
    // n h = eta held: dn = (dn/dz) dz / Omega, Omega = 1 + (h/n) dn/dh = 1 - swd/sw
    double omega = 1.0 - swd / sw;
    if (!(omega > 0.1)) omega = 1.0;  // a degenerate neighbour set: the fixed-h response
    const double scale = kKernelNorm1D * ih * ih / omega;
    // dh_a = -(h_a / n_a) dn_a (eq. 23's gradients move with h)
    hfac_[size_t(a)] = -h[size_t(a)] / (kKernelNorm1D * ih * sw);
    for (long c = clo_n_[size_t(a)]; c <= chi_n_[size_t(a)]; ++c) row[c] *= scale;
  }

  // dv_d/dB at fixed V_b, rho_i, rho_n, norm and kernel gradients (eq. 24 / 23)
  dv_.assign(n_ * size_t(2 * wv + 1), 0.0);
  norm_.assign(n_, 0.0);
  mag_.assign(n_, 0.0);
  for_each_pair(z, h, [&](size_t a, size_t b, double dz) {
    double dwa, dwb;
    const double g = pair_gradient(dz, inv_h_[a], inv_h_[b], dwa, dwb);
    const double Va = m[a] / rho_i[a], Vb = m[b] / rho_i[b];
    norm_[a] -= Vb * dz * g;
    norm_[b] -= Va * dz * g;
    double* ra = band_row(dv_, wv, long(a));
    double* rb = band_row(dv_, wv, long(b));
    if (eq24) {  // d(B_b^2 - B_a^2) = 2 B_b dB_b - 2 B_a dB_a, in the rows of a and b
      const double dB2 = B[b] * B[b] - B[a] * B[a];
      mag_[a] += Vb * dB2 * g;  // the field sums S of eq. (24), before the norm
      mag_[b] += Va * dB2 * g;
      ra[b] += Vb * g * 2.0 * B[b];
      ra[a] -= Vb * g * 2.0 * B[a];
      rb[b] += Va * g * 2.0 * B[b];
      rb[a] -= Va * g * 2.0 * B[a];
    } else {  // mag_a = sum_b V_b B_b g_ab
      ra[b] += Vb * g;
      rb[a] -= Va * g;
      mag_[a] += Vb * B[b] * g;
      mag_[b] -= Va * B[a] * g;
    }
  });
  for (long a = 0; a < n; ++a) {
    const size_t ua = size_t(a);
    const double k = 1.0 / (in.gamma_ad * (*s.rho_n)[ua]);
    double row_scale, diag_add = 0.0;
    if (eq24) {
      const double norm = (in.gradient_correction && norm_[ua] > 0.0) ? norm_[ua] : 1.0;
      row_scale = -k / (2.0 * in.mu0 * rho_i[ua] * norm);
    } else {
      row_scale = -k * B[ua] / (in.mu0 * rho_i[ua]);
      diag_add = -k * mag_[ua] / (in.mu0 * rho_i[ua]);
    }
    if (!active[ua]) row_scale = 0.0, diag_add = 0.0;
    double* row = band_row(dv_, wv, a);
    for (long c = lo_v_[ua]; c <= hi_v_[ua]; ++c) row[c] *= row_scale;
    row[a] += diag_add;
  }

  // J = dv_d/dB . dB/dn . dn/dz over the active rows, dB_b = factor_b dn_source(b) (the ion's
  // own Phi_b dn_b, or a boundary ion's copy of the edge ion's field); each row's column extent
  // kept for the solve
  w_ = wn_ + wv_;
  const long w = w_;
  jac_.assign(n_ * size_t(2 * w + 1), 0.0);
  first_.resize(n_), last_.resize(n_);
  for (long a = 0; a < n; ++a) {
    first_[size_t(a)] = last_[size_t(a)] = a;
    if (!active[size_t(a)]) continue;
    double* ja = band_row(jac_, w, a);
    const double* va = band_row(dv_, wv, a);
    for (long b = lo_v_[size_t(a)]; b <= hi_v_[size_t(a)]; ++b) {
      const double x = va[b] * (s.field_factor ? (*s.field_factor)[size_t(b)] : (*s.flux)[size_t(b)]);
      if (x == 0.0) continue;
      const long src = s.field_source ? (*s.field_source)[size_t(b)] : b;
      const double* nb = band_row(dn_, wn, src);
      const long c0 = clo_n_[size_t(src)], c1 = chi_n_[size_t(src)];
      for (long c = c0; c <= c1; ++c) ja[c] += x * nb[c];
      first_[size_t(a)] = std::min(first_[size_t(a)], c0);
      last_[size_t(a)] = std::max(last_[size_t(a)], c1);
    }
    first_[size_t(a)] = std::min(first_[size_t(a)], lo_v_[size_t(a)]);
    last_[size_t(a)] = std::max(last_[size_t(a)], hi_v_[size_t(a)]);
  }
  // The kernel gradients' own change: by the motion, d2W/dz2 (dz_a - dz_b), and by the
  // adaptive h of both ions, dg/dh dh. Eq. (23) sums B_b itself against g_ab, so this is as
  // large as the field's response everywhere. In eq. (24) it multiplies the field difference
  // and enters the gradient-correction norm: small where B^2 is smooth on the scale h, as
  // large as the kept part where it is not (the envelope edge at N = 16000, C x 0.01).
  for_each_pair(z, h, [&](size_t a, size_t b, double dz) {
    const double ia = inv_h_[a], ib = inv_h_[b], qa = std::abs(dz) * ia, qb = std::abs(dz) * ib;
    const double sgn = dz >= 0.0 ? 1.0 : -1.0;
    double dwa, dwb;
    const double g = pair_gradient(dz, ia, ib, dwa, dwb);
    const double g2 = 0.5 * kKernelNorm1D * (kernel_d2w(qa) * ia * ia * ia +
                                             kernel_d2w(qb) * ib * ib * ib);
    // d g_ab / d h_x = -(1/2) sgn (2/3) / h_x^3 (2 dw + q d2w)
    const double gha = -0.5 * sgn * kKernelNorm1D * ia * ia * ia * (2.0 * dwa + qa * kernel_d2w(qa));
    const double ghb = -0.5 * sgn * kKernelNorm1D * ib * ib * ib * (2.0 * dwb + qb * kernel_d2w(qb));
    const double dB2 = B[b] * B[b] - B[a] * B[a];
    using Row = std::tuple<size_t, size_t, double>;
    for (const auto& [r, o, sign] : {Row{a, b, 1.0}, Row{b, a, -1.0}}) {
      if (!active[r]) continue;
      const double Vo = m[o] / rho_i[o], k = 1.0 / (in.gamma_ad * (*s.rho_n)[r]);
      double cg, cz = 0.0;  // dv_r = cg dg_ab + cz (dz_a - dz_b)
      if (eq24) {
        // v_r = -k S_r / (2 mu0 rho_i norm_r); row r's pair terms S += V_o dB2 g and
        // norm -= V_o dz g (the same signs in both rows): dv = -c' (dS - m dnorm), m = S/norm
        const bool corrected = in.gradient_correction && norm_[r] > 0.0;
        const double norm = corrected ? norm_[r] : 1.0, mr = corrected ? mag_[r] / norm : 0.0;
        const double c = k / (2.0 * in.mu0 * rho_i[r] * norm);
        cg = -c * Vo * (dB2 + mr * dz);
        cz = -c * Vo * mr * g;
      } else {
        // row a: dmag_a = V_b B_b dg_ab; row b: dmag_b = -V_a B_a dg_ab; dv_r = -B_r k dmag_r
        cg = -sign * B[r] * k / (in.mu0 * rho_i[r]) * Vo * B[o];
      }
      double* jr = band_row(jac_, w, long(r));
      long& first = first_[r];
      long& last = last_[r];
      const auto add = [&](long col, double value) {  // through the position map, as dn
        const PositionMap pm = map_of(col);
        for (int i = 0; i < 2; ++i) {
          const long c = pm.source[i];
          if (pm.weight[i] == 0.0 || !active[size_t(c)]) continue;
          jr[c] += value * pm.weight[i];
          first = std::min(first, c), last = std::max(last, c);
        }
      };
      const double x = cg * g2 + cz;
      add(long(a), x);  // d(dz) = dz_a - dz_b
      add(long(b), -x);
      // (the h of boundary ions is a copy, held)
      for (const auto& [p, gh] : {std::pair<size_t, double>{a, gha}, {b, ghb}}) {
        const double* np = band_row(dn_, wn, long(p));
        const double y = cg * gh * hfac_[p];
        for (long c = clo_n_[p]; c <= chi_n_[p]; ++c) jr[c] += y * np[c];
        first = std::min(first, clo_n_[p]), last = std::max(last, chi_n_[p]);
      }
    }
  });
}

void ImplicitDrift::multiply(const std::vector<double>& x, std::vector<double>& out) const {
  const long w = w_, n = long(n_);
  out.resize(n_);
  for (long a = 0; a < n; ++a) {
    const double* ja = band_row(jac_, w, a);
    double acc = 0.0;
    for (long c = first_[size_t(a)]; c <= last_[size_t(a)]; ++c) acc += ja[c] * x[size_t(c)];
    out[size_t(a)] = acc;
  }
}

bool ImplicitDrift::factor(double diagonal, double dt) {
  factored_ = false;
  sys_.resize(n_, w_, w_);
  for (long a = 0; a < long(n_); ++a) {
    const double* ja = band_row(jac_, w_, a);
    for (long c = first_[size_t(a)]; c <= last_[size_t(a)]; ++c)
      sys_.at(size_t(a), size_t(c)) = -dt * ja[c];
    sys_.at(size_t(a), size_t(a)) += diagonal;
  }
  if (!sys_.factor()) return false;
  factored_ = true;
  factor_diagonal_ = diagonal, factor_dt_ = dt;
  return true;
}

bool ImplicitDrift::solve_factored(std::vector<double>& rhs) const {
  sys_.solve(rhs);
  return std::all_of(rhs.begin(), rhs.end(), [](double x) { return std::isfinite(x); });
}

bool ImplicitDrift::solve(double diagonal, double dt, std::vector<double>& rhs) {
  return factor(diagonal, dt) && solve_factored(rhs);
}

bool ImplicitDrift::step(const ImplicitDriftState& s, const DriftInputs& in, double dt,
                         double omega, const std::vector<double>& f,
                         const std::vector<double>& f_prev, const std::vector<double>& dz_prev,
                         std::vector<double>& dz, int reuse,
                         const std::vector<std::uint8_t>* history) {
  const size_t n = s.z->size();
  const double w = omega;
  const double c = w > 0.0 ? (1.0 + 2.0 * w) / (1.0 + w) : 1.0;
  dz.resize(n);
  for (size_t k = 0; k < n; ++k)
    dz[k] = w > 0.0 ? w * w / (1.0 + w) * dz_prev[k] + dt * ((1.0 + w) * f[k] - w * f_prev[k])
                    : dt * f[k];
  // J of an earlier step (same ions, same order) serves up to `reuse` steps, and its factors
  // too while c I - dt J is that factorisation's matrix up to a factor: the step then runs
  // with J~ = kappa J, kappa = c dt_f / (c_f dt), in both of its places (consistent for any J)
  if (will_assemble(n, reuse)) {
    assemble(s, in);
    if (!factor(c, dt)) return false;
    uses_ = 0;
  }
  double kappa = c * factor_dt_ / (factor_diagonal_ * dt);
  if (kappa < 0.8 || kappa > 1.25) {
    if (!factor(c, dt)) return false;
    kappa = 1.0;
  }
  if (w > 0.0) {
    multiply(dz_prev, jdz_);
    for (size_t k = 0; k < n; ++k) {
      if (history && !(*history)[k]) {
        // no rate history: f_prev taken as f - J~ dz_prev (the linearisation backwards),
        // which leaves the linearised BDF2 row  c dz - w^2/(1+w) dz_prev = dt (f + J~ dz)
        dz[k] = w * w / (1.0 + w) * dz_prev[k] + dt * f[k];
      } else {
        dz[k] -= w * dt * kappa * jdz_[k];
      }
    }
  }
  ++uses_;
  // (c I - dt kappa J) dz = rhs  <=>  (c_f I - dt_f J) dz = (c_f / c) rhs
  const double to_factor = factor_diagonal_ / c;
  for (double& x : dz) x *= to_factor;
  return solve_factored(dz);
}

void ImplicitDrift::invalidate() { factored_ = false; }

std::vector<double> ImplicitDrift::saved() const {
  if (!factored_) return {};
  std::vector<double> out = {double(n_), double(w_), factor_diagonal_, factor_dt_, double(uses_)};
  out.insert(out.end(), first_.begin(), first_.end());
  out.insert(out.end(), last_.begin(), last_.end());
  out.insert(out.end(), jac_.begin(), jac_.end());
  return out;
}

bool ImplicitDrift::restore(const std::vector<double>& in) {
  factored_ = false;
  if (in.empty()) return true;
  if (in.size() < 5) return false;
  for (double x : in)
    if (!std::isfinite(x)) return false;
  // sizes: whole numbers, small enough that the arithmetic below cannot overflow
  auto whole = [](double x, double hi) { return x >= 0.0 && x <= hi && x == std::floor(x); };
  if (!whole(in[0], double(in.size())) || !whole(in[1], double(in.size())) || !whole(in[4], 1e9))
    return false;
  const size_t n = size_t(in[0]);
  const long w = long(in[1]);
  if (n == 0 || in.size() != 5 + 2 * n + n * size_t(2 * w + 1)) return false;
  // the band: row a's columns first..last within the matrix and within w of the diagonal
  for (size_t a = 0; a < n; ++a) {
    const double f = in[5 + a], l = in[5 + n + a];
    if (!whole(f, double(n - 1)) || !whole(l, double(n - 1)) || f > double(a) || l < double(a) ||
        double(a) - f > double(w) || l - double(a) > double(w))
      return false;
  }
  if (!(in[3] >= 0.0)) return false;  // the factored dt
  n_ = n, w_ = int(w);
  first_.assign(in.begin() + 5, in.begin() + 5 + long(n));
  last_.assign(in.begin() + 5 + long(n), in.begin() + 5 + 2 * long(n));
  jac_.assign(in.begin() + 5 + 2 * long(n), in.end());
  if (!factor(in[2], in[3])) return false;  // the same factors, bit for bit
  uses_ = int(in[4]);
  return true;
}

std::vector<double> ImplicitDrift::jacobian_dense() const {
  std::vector<double> d(n_ * n_, 0.0);
  for (long a = 0; a < long(n_); ++a) {
    const double* ja = band_row(jac_, w_, a);
    for (long c = first_[size_t(a)]; c <= last_[size_t(a)]; ++c) d[size_t(a) * n_ + size_t(c)] = ja[c];
  }
  return d;
}

}  // namespace adl::sph
