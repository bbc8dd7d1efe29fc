// Set-up of the 2D layer: the paper's equilibrium (eq. 20) in z, uniform in x, on a lattice
// of equal-mass particles; a damped relaxation with the flux frozen; then the perturbation.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "solver/core/params.hpp"
#include "solver/linear/linear_layer.hpp"
#include "solver/physics/layer.hpp"
#include "solver/sph2d/implicit_drift2d.hpp"
#include "solver/sph2d/slab_gravity.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::sph2d {
namespace {

// Rows of particles in z > 0 (mirrored below): each row holds the column n m / L_x of its
// band and sits at the band's middle in the mass coordinate sigma = tanh(z / z_inf); the
// particles in a row are a power of two (so the lattice repeats every L_x / n_min) with a
// spacing near sqrt(m / rho), so that the spacing along x and z is about the same.
struct Row {
  double z;
  long n;
};
std::vector<Row> lattice_rows(const Sph2dConfig& c, double m) {
  std::vector<Row> rows;
  const double sigma_edge = std::tanh(c.z_edge / c.z_inf);
  double sigma = 0.0;
  while (true) {
    const double z0 = c.z_inf * std::atanh(std::min(sigma, 1.0 - 1e-15));
    const double spacing = std::sqrt(m / layer::initial_rho(z0, c.alpha0));
    const long n = std::max(1L, long(std::exp2(std::round(std::log2(c.lx / spacing)))));
    const double band = double(n) * m / c.lx;
    if (sigma + 0.5 * band > sigma_edge) break;
    rows.push_back({c.z_inf * std::atanh(sigma + 0.5 * band), n});
    sigma += band;
  }
  return rows;
}

// The relative density f(|z|) = drho / rho0 of the fastest even eigenmode at k (adlayer
// linear), normalised to 1 at the mid-plane; uniform, or a k where no mode grows (the
// "fastest" of the oscillating ones is then no particular one): f = 1.
std::function<double(double)> even_mode_shape(const Sph2dConfig& c) {
  if (c.mode_shape == ModeShape::Uniform) return [](double) { return 1.0; };
  linear::LayerModel model;
  model.alpha0 = c.alpha0;
  model.tau = c.tau;
  model.eps = c.eps;
  const linear::Mode mode = linear::fastest_mode(model, c.k_mode(), linear::Parity::Even,
                                                 c.drift ? linear::Flux::Drift : linear::Flux::Frozen);
  if (!(mode.growth_rate > linear::LinearOptions{}.growth_floor)) return [](double) { return 1.0; };
  std::vector<double> z = mode.z, f(mode.z.size());
  for (size_t j = 0; j < z.size(); ++j) f[j] = mode.drho[j] / layer::initial_rho(z[j], c.alpha0);
  const double f0 = f.front();
  for (double& v : f) v /= f0;
  return [z, f](double zz) {
    zz = std::abs(zz);
    if (zz <= z.front()) return f.front();
    if (zz >= z.back()) return f.back();
    const size_t j = size_t(std::upper_bound(z.begin(), z.end(), zz) - z.begin());
    const double w = (zz - z[j - 1]) / (z[j] - z[j - 1]);
    return (1 - w) * f[j - 1] + w * f[j];
  };
}

}  // namespace

Sph2dSolver::Sph2dSolver(const Params& params) : Sph2dSolver(Sph2dConfig::from(params)) {}

Sph2dSolver::Sph2dSolver(const Sph2dConfig& config) : cfg_(config) {
  if (!(cfg_.lx > 0) || !(cfg_.z_edge > 0) || cfg_.particles < 4)
    throw std::invalid_argument("sph2d: the box, the edge and the particle count must be positive");
  place_lattice();
  SlabGravityConfig g;
  g.lx = cfg_.lx;
  g.nx = cfg_.mesh_x;
  g.nz = cfg_.mesh_z;
  g.four_pi_G = 2.0;
  g.threads = cfg_.threads;
  gravity_ = std::make_unique<SlabGravity>(g);
  if (cfg_.drift && cfg_.drift_step == DriftStep::Implicit)
    implicit_ = std::make_unique<ImplicitDrift2d>();
  relax();
  perturb();
}

Sph2dSolver::~Sph2dSolver() = default;

void Sph2dSolver::place_lattice() {
  const double sigma_edge = std::tanh(cfg_.z_edge / cfg_.z_inf);
  const double mass = 2.0 * cfg_.lx * sigma_edge;  // both halves
  const double m = mass / double(cfg_.particles / 2);
  const std::vector<Row> rows = lattice_rows(cfg_, m);
  if (rows.empty()) throw std::invalid_argument("sph2d: too few particles for one row");
  long count = 0;
  for (const Row& r : rows) count += 2 * r.n;
  n_.resize(size_t(count));
  const bool magnetised = cfg_.alpha0 > 0.0;
  i_.resize(magnetised ? size_t(count) : 0);
  size_t k = 0;
  double sigma_top = 0.0;
  for (size_t j = 0; j < rows.size(); ++j) {
    const Row& r = rows[j];
    const double dx = cfg_.lx / double(r.n), offset = (j % 2) * 0.5 * dx;
    const double rho = layer::initial_rho(r.z, cfg_.alpha0);
    const double h = cfg_.eta * std::sqrt(m / rho);
    for (int side : {1, -1})
      for (long i = 0; i < r.n; ++i, ++k) {
        n_.x[k] = offset + (double(i) + 0.5) * dx;
        n_.z[k] = side * r.z;
        n_.m[k] = m;
        n_.h[k] = h;
        if (magnetised) {
          i_.x[k] = n_.x[k];
          i_.z[k] = n_.z[k];
          i_.flux[k] = m * layer::initial_B(r.z, cfg_.alpha0) / rho;  // B / rho of eq. (20)
          i_.h[k] = h;
          i_.id[k] = long(k);
        }
      }
    sigma_top += double(r.n) * m / cfg_.lx;
  }
  // the envelope's pressures at the lattice's top: gas rho, magnetic B^2 = alpha0 rho
  const double z_top = cfg_.z_inf * std::atanh(sigma_top);
  p_surface_ = layer::initial_rho(z_top, cfg_.alpha0);
  pb_surface_ = cfg_.alpha0 * p_surface_;
  flux_initial_ = 0.0;
  for (double f : i_.flux) flux_initial_ += f;
}

// Damped evolution with the flux frozen, until the lattice sits in its discrete equilibrium.
void Sph2dSolver::relax() {
  const bool drift = cfg_.drift;
  cfg_.drift = false;
  damping_ = 3.0;
  compute_state();
  while (t_ < cfg_.relax_time) step(cfg_.relax_time - t_);
  damping_ = 0.0;
  cfg_.drift = drift;
  for (size_t a = 0; a < n_.size(); ++a) n_.vx[a] = n_.vz[a] = 0.0;
  t_ = 0.0;
  steps_ = 0;
  compute_state();
}

// Displacements of both species: even, xi_x = -(A / k) f(z) sin(k x) (density
// rho0 (1 + A f(z) cos(k x)), f the eigenmode's shape or 1); odd, xi_z = A z_inf cos(k x); noise, the even form summed over the box's
// modes 1..n_max with random phases and an rms relative amplitude A.
void Sph2dSolver::perturb() {
  if (cfg_.perturbation == Perturbation::None || cfg_.amplitude == 0.0) return;
  std::vector<double> kx, ax, phase;
  if (cfg_.perturbation == Perturbation::Mode) {
    kx.push_back(cfg_.k_mode());
    ax.push_back(cfg_.amplitude);
    phase.push_back(0.0);
  } else {
    std::mt19937_64 rng(cfg_.seed);
    const double spacing = std::sqrt(n_.m[0] / layer::initial_rho(0.0, cfg_.alpha0));
    const int modes = std::clamp(int(cfg_.lx / (4.0 * spacing)), 1, 256);  // >= 4 spacings
    for (int n = 1; n <= modes; ++n) {
      kx.push_back(2.0 * si::pi * n / cfg_.lx);
      ax.push_back(cfg_.amplitude * std::sqrt(2.0 / modes));
      phase.push_back(2.0 * si::pi * double(rng() >> 11) * 0x1.0p-53);
    }
  }
  const bool even = cfg_.parity == Parity::Even || cfg_.perturbation == Perturbation::Noise;
  const std::function<double(double)> shape =
      cfg_.perturbation == Perturbation::Mode && even ? even_mode_shape(cfg_)
                                                      : [](double) { return 1.0; };
  auto displace = [&](std::vector<double>& x, std::vector<double>& z) {
    for (size_t a = 0; a < x.size(); ++a) {
      double dx = 0, dz = 0;
      const double f = even ? shape(z[a]) : 1.0;
      for (size_t m = 0; m < kx.size(); ++m) {
        if (even)
          dx -= f * ax[m] / kx[m] * std::sin(kx[m] * x[a] + phase[m]);
        else
          dz += ax[m] * cfg_.z_inf * std::cos(kx[m] * x[a] + phase[m]);
      }
      x[a] += dx;
      z[a] += dz;
    }
  };
  displace(n_.x, n_.z);
  displace(i_.x, i_.z);
  compute_state();
}

}  // namespace adl::sph2d
