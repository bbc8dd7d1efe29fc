// One evaluation of the 2D layer's state, second half: the forces.
#include <algorithm>
#include <cmath>

#include "solver/sph2d/kernel2d.hpp"
#include "solver/sph2d/magnetic_pressure.hpp"
#include "solver/sph2d/parallel.hpp"
#include "solver/sph2d/slab_gravity.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::sph2d {

// The magnetic pressure P = B^2 (layer units) on the ions, in the symmetric grad-h form with
// the flux as the "mass" and B as the "density", less the envelope's P_s (it holds the
// surface field as the removed envelope did): F_a = -Phi_a sum_b Phi_b [(P_a - P_s) /
// (Omega_a B_a^2) grad W(h_a) + (P_b - P_s) / (Omega_b B_b^2) grad W(h_b)], the force on ion
// a's volume Phi_a / B_a, pairwise antisymmetric. The drift (eq. 24 in vector form): v_d = tau f / (2 rho_n rho_i'), f = F B / Phi.
void Sph2dSolver::magnetic_force_and_drift() {
  [[maybe_unused]] const int adl_threads = cfg_.threads;
  const long n = long(i_.size());
  const double ps = pb_surface_;
  auto weight = [&](size_t b) { return magnetic_pair_weight(i_.B[b], i_.omega[b], ps); };
  ADL_PARALLEL_FOR
  for (long a = 0; a < n; ++a) {
    double fx = 0, fz = 0;
    const double ha = i_.h[a], wa = weight(size_t(a));
    grid_i_.for_each_near(i_.x[a], i_.z[a], ha, true, [&](size_t b, double dx, double dz, double r2) {
      if (r2 <= 0.0) return;
      const double r = std::sqrt(r2);
      const double g = kernel2d_terms(r, ha).f * wa + kernel2d_terms(r, i_.h[b]).f * weight(b);
      fx -= i_.flux[b] * g * dx;
      fz -= i_.flux[b] * g * dz;
    });
    i_.fx[a] = i_.flux[a] * fx;
    i_.fz[a] = i_.flux[a] * fz;
    const double c = cfg_.drift ? drift_coefficient(cfg_.tau, i_.B[a], i_.flux[a], i_.rho_n[a],
                                                    i_.rho_i[a])
                                : 0.0;
    i_.vdx[a] = c * i_.fx[a];
    i_.vdz[a] = c * i_.fz[a];
  }
  // the drag: each ion's force handed to its neutral neighbours by their kernel weights
  // (serial, fixed order: bit-identical for any thread count)
  std::fill(n_.dragx.begin(), n_.dragx.end(), 0.0);
  std::fill(n_.dragz.begin(), n_.dragz.end(), 0.0);
  for (size_t a = 0; a < i_.size(); ++a) {
    if (i_.shepard[a] <= 0.0) continue;
    const double sx = i_.fx[a] / i_.shepard[a], sz = i_.fz[a] / i_.shepard[a];
    for (size_t k = nb_start_[a]; k < nb_start_[a + 1]; ++k) {
      n_.dragx[nb_index_[k]] += sx * nb_weight_[k];
      n_.dragz[nb_index_[k]] += sz * nb_weight_[k];
    }
  }
  for (size_t b = 0; b < n_.size(); ++b) {
    n_.dragx[b] /= n_.m[b];
    n_.dragz[b] /= n_.m[b];
  }
}

// Pressure less the envelope's total pressure p_s on the surface (it holds the cut layer as
// the removed envelope did), and the Monaghan (1992) viscosity, symmetric grad-h form.
void Sph2dSolver::neutral_forces() {
  [[maybe_unused]] const int adl_threads = cfg_.threads;
  const long n = long(n_.size());
  const double alpha = cfg_.av_alpha, beta = cfg_.av_beta, ps = p_surface_;
  ADL_PARALLEL_FOR
  for (long a = 0; a < n; ++a) {
    double ax = 0, az = 0, vsig = 2.0;
    const double ha = n_.h[a], rho_a = n_.rho[a];
    const double pa = (n_.p[a] - ps) / (n_.omega[a] * rho_a * rho_a);
    grid_n_.for_each_near(n_.x[a], n_.z[a], ha, true, [&](size_t b, double dx, double dz, double r2) {
      if (r2 <= 0.0) return;
      const double r = std::sqrt(r2), hb = n_.h[b], rho_b = n_.rho[b];
      const double fa = kernel2d_terms(r, ha).f, fb = kernel2d_terms(r, hb).f;
      const double pb = (n_.p[b] - ps) / (n_.omega[b] * rho_b * rho_b);
      double g = pa * fa + pb * fb;
      const double vr = (n_.vx[a] - n_.vx[b]) * dx + (n_.vz[a] - n_.vz[b]) * dz;
      if (vr < 0.0) {
        const double hm = 0.5 * (ha + hb);
        const double mu = hm * vr / (r2 + 0.01 * hm * hm);
        g += (-alpha * mu + beta * mu * mu) / (0.5 * (rho_a + rho_b)) * 0.5 * (fa + fb);
        vsig = std::max(vsig, 2.0 - 3.0 * vr / r);
      }
      ax -= n_.m[b] * g * dx;
      az -= n_.m[b] * g * dz;
    });
    n_.ax[a] = ax;
    n_.az[a] = az;
    n_.vsig[a] = vsig;
  }
}

void Sph2dSolver::gravity() {
  if (!cfg_.gravity) {
    std::fill(n_.gx.begin(), n_.gx.end(), 0.0);
    std::fill(n_.gz.begin(), n_.gz.end(), 0.0);
    return;
  }
  gravity_->accelerations(n_.x.data(), n_.z.data(), n_.m.data(), n_.size(), n_.gx.data(),
                          n_.gz.data());
}

void Sph2dSolver::sum_accelerations() {
  for (size_t a = 0; a < n_.size(); ++a) {
    n_.ax[a] += n_.dragx[a] + n_.gx[a] - damping_ * n_.vx[a];
    n_.az[a] += n_.dragz[a] + n_.gz[a] - damping_ * n_.vz[a];
  }
}

}  // namespace adl::sph2d
