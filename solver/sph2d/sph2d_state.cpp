// One evaluation of the 2D layer's state, first half: neighbours, densities and the
// ions' view of the neutrals (sph2d_solver.hpp lists the pipeline).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/physics/layer.hpp"
#include "solver/sph2d/kernel2d.hpp"
#include "solver/sph2d/parallel.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::sph2d {
namespace {

constexpr int kMaxHIterations = 50;
constexpr double kHTolerance = 1e-8;

// Smoothing length of one particle from its "density" sum (mass or flux per kernel):
// solves sum_b q_b W(r_ab, h) = q_a (eta / h)^2 by Newton's method; returns the sum, h and
// the grad-h factor Omega = 1 + h / (2 rho) d rho / dh.
struct HSolution {
  double rho, h, omega;
};
HSolution solve_h(const CellGrid& grid, const double* q, double xa, double za, double qa,
                  double h, double eta) {
  double rho = 0.0, drho = 0.0;
  auto sums = [&](double hh) {  // rho and d rho / dh at hh
    rho = 0.0;
    drho = 0.0;
    grid.for_each_near(xa, za, hh, false, [&](size_t b, double, double, double r2) {
      const KernelTerms k = kernel2d_terms(std::sqrt(r2), hh);
      rho += q[b] * k.w;
      drho += q[b] * k.dwdh;
    });
  };
  for (int it = 0; it < kMaxHIterations; ++it) {
    sums(h);
    const double target = qa * eta * eta / (h * h);
    const double f = rho - target, df = drho + 2.0 * target / h;
    double h_new = df != 0.0 ? h - f / df : 1.2 * h;
    h_new = std::clamp(h_new, 0.8 * h, 1.25 * h);
    const bool done = std::abs(h_new - h) < kHTolerance * h;
    h = h_new;
    if (done) break;
  }
  sums(h);  // at the final h
  return {rho, h, 1.0 + h / (2.0 * rho) * drho};
}

void wrap_x(std::vector<double>& x, double lx) {
  for (double& v : x) {
    v = std::fmod(v, lx);
    if (v < 0.0) v += lx;
    if (v >= lx) v = 0.0;
  }
}

}  // namespace

void Sph2dSolver::build_grids() {
  wrap_x(n_.x, cfg_.lx);
  wrap_x(i_.x, cfg_.lx);
  double h_min = cfg_.lx;
  for (double h : n_.h) h_min = std::min(h_min, h);
  rebuild_grids(std::max(2.0 * h_min, cfg_.lx / 4096.0));
}

// The cell lists of both species with cells of `cell` (a restored state's own, so its
// neighbour visits, and sums, are in the original order).
void Sph2dSolver::rebuild_grids(double cell) {
  grid_cell_ = cell;
  grid_n_.build(n_.x.data(), n_.z.data(), n_.h.data(), n_.size(), cfg_.lx, grid_cell_);
  if (i_.size())
    grid_i_.build(i_.x.data(), i_.z.data(), i_.h.data(), i_.size(), cfg_.lx, grid_cell_);
}

void Sph2dSolver::neutral_density() {
  [[maybe_unused]] const int adl_threads = cfg_.threads;
  const long n = long(n_.size());
  ADL_PARALLEL_FOR
  for (long a = 0; a < n; ++a) {
    const HSolution s =
        solve_h(grid_n_, n_.m.data(), n_.x[a], n_.z[a], n_.m[a], n_.h[a], cfg_.eta);
    n_.rho[a] = s.rho;
    n_.h[a] = s.h;
    n_.omega[a] = s.omega;
    n_.p[a] = s.rho;  // isothermal, a = 1 in layer units
  }
}

void Sph2dSolver::ion_field() {
  [[maybe_unused]] const int adl_threads = cfg_.threads;
  const long n = long(i_.size());
  ADL_PARALLEL_FOR
  for (long a = 0; a < n; ++a) {
    const HSolution s =
        solve_h(grid_i_, i_.flux.data(), i_.x[a], i_.z[a], i_.flux[a], i_.h[a], cfg_.eta);
    i_.B[a] = s.rho;
    i_.h[a] = s.h;
    i_.omega[a] = s.omega;
  }
}

// f(b, W(r_ab, h_a)) for every neutral b within the ion a's kernel.
template <class F>
void Sph2dSolver::for_each_neutral_of_ion(size_t a, F&& f) const {
  const double h = i_.h[a];
  grid_n_.for_each_near(i_.x[a], i_.z[a], h, false, [&](size_t b, double, double, double r2) {
    const double w = kernel2d(std::sqrt(r2), h);
    if (w > 0.0) f(b, w);
  });
}

// At each ion, with the ion's h: the neutral density sum (eq. 2 needs it), the neutral
// volumes' kernel sum S (Shepard), the neutral velocity (eq. 26) and the neighbour list that
// hands the ion's force to the neutrals (two passes: counts, then the list); and how many
// neutrals' own kernels reach the ion (none: the ion is bared).
void Sph2dSolver::ion_neutral_sums() {
  [[maybe_unused]] const int adl_threads = cfg_.threads;
  const long n = long(i_.size());
  nb_count_.resize(i_.size());
  ADL_PARALLEL_FOR
  for (long a = 0; a < n; ++a) {
    double rho = 0, s = 0, vx = 0, vz = 0;
    size_t count = 0;
    for_each_neutral_of_ion(size_t(a), [&](size_t b, double w) {
      const double vol = n_.m[b] / n_.rho[b];
      rho += n_.m[b] * w;
      s += vol * w;
      vx += vol * w * n_.vx[b];
      vz += vol * w * n_.vz[b];
      ++count;
    });
    i_.rho_n[a] = rho;
    i_.shepard[a] = s;
    i_.vnx[a] = s > 0 ? vx / s : 0.0;
    i_.vnz[a] = s > 0 ? vz / s : 0.0;
    i_.rho_i[a] = rho > 0 ? layer::drift_denominator(rho, cfg_.eps) : 0.0;
    nb_count_[size_t(a)] = count;
    // bared (paper section 3): in no neutral's neighbourhood, r >= 2 h_n for every neutral
    size_t covering = 0;
    grid_n_.for_each_near(i_.x[a], i_.z[a], 0.0, true, [&](size_t, double, double, double) { ++covering; });
    i_.covering[a] = double(covering);
  }
  nb_start_.resize(i_.size() + 1);
  nb_start_[0] = 0;
  for (size_t a = 0; a < i_.size(); ++a) nb_start_[a + 1] = nb_start_[a] + nb_count_[a];
  nb_index_.resize(nb_start_.back());
  nb_weight_.resize(nb_start_.back());
  ADL_PARALLEL_FOR
  for (long a = 0; a < n; ++a) {
    size_t k = nb_start_[size_t(a)];
    for_each_neutral_of_ion(size_t(a), [&](size_t b, double w) {
      nb_index_[k] = b;
      nb_weight_[k] = n_.m[b] / n_.rho[b] * w;
      ++k;
    });
  }
}

void Sph2dSolver::compute_state() {
  build_grids();
  neutral_density();
  grid_n_.refresh_reach(n_.h.data(), n_.size());
  if (i_.size()) {
    ion_field();
    grid_i_.refresh_reach(i_.h.data(), i_.size());
    ion_neutral_sums();
  }
  magnetic_force_and_drift();
  neutral_forces();
  gravity();
  sum_accelerations();
  check_finite();
}

void Sph2dSolver::check_finite() const {
  for (size_t a = 0; a < n_.size(); ++a)
    if (!std::isfinite(n_.ax[a] + n_.az[a] + n_.rho[a] + n_.x[a] + n_.z[a]))
      throw std::runtime_error("sph2d: neutral " + std::to_string(a) + " is not finite at t~ = " +
                               std::to_string(time()) + " (x, z, rho or the acceleration)");
  for (size_t a = 0; a < i_.size(); ++a)
    if (!std::isfinite(i_.vdx[a] + i_.vdz[a] + i_.B[a] + i_.x[a] + i_.z[a]))
      throw std::runtime_error("sph2d: ion " + std::to_string(i_.id[a]) +
                               " is not finite at t~ = " + std::to_string(time()) +
                               " (x, z, B or the drift)");
}

}  // namespace adl::sph2d
