#include "solver/sph/sph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/sph/density.hpp"
#include "solver/sph/ion_stepper.hpp"
#include "solver/sph/ions.hpp"
#include "solver/sph/sph_common.hpp"
#include "solver/sph/threads.hpp"

namespace adl::sph {

SphSolver::SphSolver(const Params& params) : SphSolver(SphConfig::from(params)) {}

SphSolver::~SphSolver() = default;

SphSolver::SphSolver(const SphConfig& config)
    : cfg_(config), stepper_(IonStepper::make(cfg_)), energy_(Thermodynamics::make(cfg_)) {
  to_tilde_time_ = cfg_.code.time / cfg_.tilde.time;
  if (cfg_.closed() && cfg_.energy)
    throw std::invalid_argument("sph: sph_boundary_field = closed is isothermal only; set "
                                "energy_equation = false or another sph_boundary_field");
  set_particle_threads(cfg_.threads);
  set_up();
  if (cfg_.relax_dynamical_times > 0.0) relax();
  // a perturbation of the relaxed equilibrium (tests: the layer breathes)
  energy_->scale_energy(n_, cfg_.initial_u_factor);
  compute_state();
  rho_c_first_ = central_density() * cfg_.code.density / cfg_.tilde.density;
}

namespace {

// The neutrals' positions, flags and masses of eqs. (20)-(21), boundary particles included
// (per_side of them on each side).
struct Layout {
  std::vector<double> z, mass;
  std::vector<std::uint8_t> flag;
  long per_side = 0;
};

// Cloud particles placed by inverting the cumulative mass sigma(z) = sigma_inf tanh(z / z_inf)
// between -edge and +edge; boundary particles continue the outermost spacing for
// boundary_depth smoothing lengths beyond each side, each with the mass rho(z) * spacing of
// eq. (20).
Layout initial_layout(const SphConfig& cfg) {
  const long per_species = cfg.particles / 2;
  const long per_side = long(std::ceil(cfg.boundary_depth * cfg.eta - 1e-9));
  const long cloud = per_species - 2 * per_side;
  if (cloud < 8)
    throw std::runtime_error("sph: sph_particles = " + std::to_string(cfg.particles) +
                             " leaves " + std::to_string(cloud) +
                             " cloud particles per species after the boundary regions; "
                             "raise sph_particles or lower sph_boundary_depth");
  const double sigma_edge = cfg.sigma_inf * std::tanh(cfg.cloud_edge);
  const double m = 2.0 * sigma_edge / double(cloud);
  Layout l;
  l.per_side = per_side;
  std::vector<double>& z = l.z;
  z.resize(static_cast<size_t>(per_species));
  l.flag.assign(z.size(), std::uint8_t(Flag::Cloud));
  std::vector<double> cloud_mass(z.size(), m);
  if (!cfg.sqrt_density_placement) {  // equal masses
    for (long k = 0; k < cloud; ++k) {
      const double s = -sigma_edge + (double(k) + 0.5) * m;
      z[size_t(per_side + k)] = cfg.z_inf * std::atanh(s / cfg.sigma_inf);
    }
  } else {
    // spacing ~ rho^{-1/2}: uniform in the Gudermannian gd(x) = 2 atan(tanh(x/2)) = int sech,
    // x = z / z_inf; each particle carries the exact eq. (20) mass of its cell
    // sigma_inf [tanh(x_{k+1/2}) - tanh(x_{k-1/2})], cell edges midway in gd.
    const double g_edge = 2.0 * std::atan(std::tanh(0.5 * cfg.cloud_edge));
    const double dg = 2.0 * g_edge / double(cloud);
    const auto x_of = [](double g) { return 2.0 * std::atanh(std::tan(0.5 * g)); };
    for (long k = 0; k < cloud; ++k) {
      const double g = -g_edge + (double(k) + 0.5) * dg;
      z[size_t(per_side + k)] = cfg.z_inf * x_of(g);
      cloud_mass[size_t(per_side + k)] =
          cfg.sigma_inf * (std::tanh(x_of(g + 0.5 * dg)) - std::tanh(x_of(g - 0.5 * dg)));
    }
  }
  const double spacing = z[size_t(per_side + cloud - 1)] - z[size_t(per_side + cloud - 2)];
  for (long j = 1; j <= per_side; ++j) {
    z[size_t(per_side + cloud - 1 + j)] = z[size_t(per_side + cloud - 1)] + double(j) * spacing;
    z[size_t(per_side - j)] = z[size_t(per_side)] - double(j) * spacing;
    l.flag[size_t(per_side + cloud - 1 + j)] = l.flag[size_t(per_side - j)] =
        std::uint8_t(Flag::Boundary);
  }
  l.mass.resize(z.size());
  for (size_t k = 0; k < z.size(); ++k) {
    // boundary particles carry the mass of eq. (20) over their spacing, so the density keeps
    // falling beyond the edge (a constant-mass continuation would put a flat density there
    // and the edge would fall in under gravity)
    const double c = std::cosh(z[k] / cfg.z_inf);
    l.mass[k] = is_cloud(l.flag[k]) ? cloud_mass[k] : cfg.rho0 / (c * c) * spacing;
  }
  return l;
}

}  // namespace

// Initial state, eqs. (20)-(21): the neutrals of initial_layout, their SPH density; ions at
// the same positions, B^2 = 2 alpha0 mu0 p = 2 alpha0 a^2 rho (B^2/2mu0 = alpha0 p), rho the
// SPH density there.
void SphSolver::set_up() {
  const Layout l = initial_layout(cfg_);
  const std::vector<double>& z = l.z;
  n_.resize(z.size());
  i_.resize(z.size());
  for (size_t k = 0; k < z.size(); ++k) {
    n_.z[k] = i_.z[k] = z[k];
    n_.mass[k] = l.mass[k];
    n_.flag[k] = i_.flag[k] = l.flag[k];
    n_.id[k] = i_.id[k] = long(k);
  }
  for (size_t k = 0; k < z.size(); ++k) {  // first guess: eta times the local spacing
    const size_t lo = k > 0 ? k - 1 : k, hi = k + 1 < z.size() ? k + 1 : k;
    n_.h[k] = cfg_.eta * (z[hi] - z[lo]) / double(hi - lo);
  }
  density_and_smoothing_length(n_.z, n_.mass, n_.h, n_.rho, cfg_.eta, cfg_.h_tolerance);
  rho_floor_ = 1e-8 * cfg_.rho0;
  // ions: the field from the SPH density at the ion (discrete equilibrium of the layer)
  i_.h = n_.h;
  i_.flux.assign(z.size(), 1.0);
  frozen_field(i_.z, i_.flux, i_.h, i_.number, i_.B, cfg_.eta, cfg_.h_tolerance);
  const double a = cfg_.sound_speed;
  for (size_t k = 0; k < z.size(); ++k) {
    const double B = std::sqrt(2.0 * cfg_.alpha0 * kMu0) * a * std::sqrt(n_.rho[k]);
    i_.flux[k] = B / i_.number[k];
    i_.mass[k] = ion_density(n_.rho[k], cfg_.ion_c, cfg_.ion_c_prime) / i_.number[k];
  }
  energy_->initialise(n_, cfg_);  // energy equation: u of p = a^2 rho
  // the boundary ions are rebuilt at every evaluation (rebuild_boundary_ions)
  std::vector<char> keep(i_.size());
  for (size_t k = 0; k < i_.size(); ++k) keep[k] = is_cloud(i_.flag[k]);
  i_.keep_only(keep);
  boundary_ions_per_side_ = size_t(l.per_side);
}

// Damped relaxation into the discrete magnetohydrostatic equilibrium before t = 0: the
// particle layout of eq. (20) is an equilibrium of the continuum equations, but at the
// edges, where the kernel spans an e-fold of the density, the SPH forces do not balance
// (the outermost particles would fall in at a sizeable fraction of g). With the field
// frozen into the neutrals (no drift) the neutrals move under all forces with their velocity
// damped on one dynamical time a / (2 pi G sigma_inf), for relax_dynamical_times of them;
// then velocities are reset and the clock starts. The interior moves by the discretisation
// error only (measured in the tests).
void SphSolver::relax() {
  const bool drift_on = cfg_.drift;
  cfg_.drift = false;
  const double t_dyn = cfg_.sound_speed / (2.0 * si::pi * kG * cfg_.sigma_inf);
  const double t_end = cfg_.relax_dynamical_times * t_dyn;
  double t = 0.0;
  compute_state();
  long max_id = 0;
  for (long id : n_.id) max_id = std::max(max_id, id);
  std::vector<double> twin(size_t(max_id + 1), 0.0);  // neutral position by id
  while (t < t_end) {
    // C <= 0.3: leapfrog needs omega dt < 2 for the shortest waves, omega ~ c_ms pi / spacing
    const double dt = std::min(std::min(cfg_.courant, 0.3) * terms_.hydrodynamic(), t_end - t);
    const double damp = std::exp(-dt / t_dyn);
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = (n_.v[k] + n_.acc[k] * dt) * damp;
    drift(n_.z, n_.v, dt);
    // the field frozen into the neutrals: each ion stays on the neutral it started on (same
    // id), so no ion leaves the neutrals' edge before the clock starts
    for (size_t k = 0; k < n_.size(); ++k) twin[size_t(n_.id[k])] = n_.z[k];
    for (size_t k = 0; k < i_.size(); ++k)
      if (is_cloud(i_.flag[k])) i_.z[k] = twin[size_t(i_.id[k])];
    compute_state();
    t += dt;
    ++relax_steps_;
  }
  std::fill(n_.v.begin(), n_.v.end(), 0.0);
  std::fill(i_.v_prev.begin(), i_.v_prev.end(), 0.0);
  cfg_.drift = drift_on;
  bared_.clear();
}

}  // namespace adl::sph
