#include "solver/sph/sph_solver.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "solver/sph/boundaries.hpp"
#include "solver/sph/density.hpp"
#include "solver/sph/energy.hpp"
#include "solver/sph/forces.hpp"
#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/sph/stability.hpp"
#include "solver/sph/threads.hpp"

namespace adl::sph {
namespace {

constexpr double kG = 1.0;    // code units
constexpr double kMu0 = 1.0;  // code units
// The forward-Euler limit of the SPH drift operator that RKL2 builds its stages on, in units
// of h^2/(2D). Measured at eta = 2 (explicit drift, paper case, N = 250-4000): stable at 1.6
// and 2.0, unstable (detected) at 2.4; 1.2 keeps 40 % margin (docs/sph.md).
constexpr double kRkl2ExplicitLimit = 1.2;
constexpr int kRkl2MaxStages = 32;  // per RKL2 step (drift_ions_rkl2)

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

}  // namespace

SphConfig SphConfig::from(const Params& p) {
  SphConfig c;
  c.code = CodeUnits::paper();
  c.tilde = p.tilde_units();
  const CodeUnits& u = c.code;
  c.particles = p.integer("sph_particles");
  c.rho0 = p.real("rho0") / u.density;
  c.sound_speed = p.real("sound_speed") / u.velocity;
  c.alpha0 = p.real("alpha0");
  c.gamma_ad = p.real("gamma_ad") / u.gamma_ad;
  c.ion_c = p.real("ion_c") / std::sqrt(u.density);              // kg^1/2 m^-3/2 = density^1/2
  c.ion_c_prime = p.real("ion_c_prime") / std::pow(u.density, 2.5);  // density^5/2
  c.z_inf = c.sound_speed * std::sqrt((1.0 + c.alpha0) / (2.0 * si::pi * kG * c.rho0));
  c.sigma_inf = c.rho0 * c.z_inf;  // int_0^inf rho0 sech^2(z/z_inf) dz
  c.drift = p.boolean("sph_drift");
  c.gravity = p.boolean("sph_gravity");
  c.drift_formula = p.choice("sph_drift_formula") == "eq23" ? DriftFormula::Eq23
                                                            : DriftFormula::Eq24;
  const std::string ts = p.choice("sph_timestep");
  c.timestep = ts == "paper" ? TimestepMode::Paper
               : ts == "rkl2"    ? TimestepMode::Rkl2
               : ts == "implicit" ? TimestepMode::Implicit
               : ts == "courant" ? TimestepMode::Courant
                                 : TimestepMode::Diffusion;
  c.integrator = p.choice("sph_integrator") == "simple" ? Integrator::Simple : Integrator::Kdk;
  c.courant = p.real("sph_courant");
  c.eta = p.real("sph_eta");
  c.h_tolerance = p.real("sph_h_tolerance");
  c.viscosity = {p.real("sph_av_alpha"), p.real("sph_av_beta")};
  c.ion_viscosity = {p.real("sph_ion_av_alpha"), p.real("sph_ion_av_beta")};
  c.neville_points = int(p.integer("sph_neville_points"));
  c.jacobian_reuse = int(p.integer("sph_jacobian_reuse"));
  c.cloud_edge = p.real("sph_cloud_edge");
  c.boundary_depth = p.real("sph_boundary_depth");
  c.max_steps = p.integer("sph_max_steps");
  c.relax_dynamical_times = p.real("sph_relax");
  const std::string bf = p.choice("sph_boundary_field");
  c.boundary_field = bf == "alpha"      ? SphConfig::BoundaryField::Alpha
                     : bf == "envelope" ? SphConfig::BoundaryField::Envelope
                                        : SphConfig::BoundaryField::Constant;
  c.boundary_pair_spacing = p.choice("sph_boundary_spacing") == "edge_pair";
  c.edge_ions_escape = p.choice("sph_edge_ions") == "escape";
  c.boundary_linear = p.choice("sph_boundary_extrapolation") == "linear";
  c.gradient_correction = p.boolean("sph_gradient_correction");
  c.sqrt_density_placement = p.choice("sph_placement") == "sqrt_density";
  c.min_dt_ratio = p.real("sph_min_dt_ratio");
  c.threads = int(p.integer("sph_threads"));
  c.energy = p.boolean("energy_equation");
  c.thermal = thermal::ThermalConfig::from(p);
  return c;
}

SphSolver::SphSolver(const Params& params) : SphSolver(SphConfig::from(params)) {}

SphSolver::SphSolver(const SphConfig& config) : cfg_(config) {
  to_tilde_time_ = cfg_.code.time / cfg_.tilde.time;
  set_particle_threads(cfg_.threads);
  set_up();
  if (cfg_.relax_dynamical_times > 0.0) relax();
  // a perturbation of the relaxed equilibrium (tests: the layer breathes)
  if (cfg_.energy && cfg_.initial_u_factor != 1.0)
    for (double& u : n_.u) u *= cfg_.initial_u_factor;
  compute_state();
  rho_c_first_ = central_density() * cfg_.code.density / cfg_.tilde.density;
}

// Initial state, eqs. (20)-(21): equal-mass neutrals placed by inverting the cumulative mass
// sigma(z) = sigma_inf tanh(z / z_inf) between -edge and +edge; boundary particles continue
// the outermost spacing for boundary_depth smoothing lengths beyond each side, each with the
// mass rho(z) * spacing of eq. (20); ions at the same positions, B^2 = 2 alpha0 mu0 p =
// 2 alpha0 a^2 rho (B^2/2mu0 = alpha0 p), rho the SPH density there.
void SphSolver::set_up() {
  const long per_species = cfg_.particles / 2;
  const long per_side = long(std::ceil(cfg_.boundary_depth * cfg_.eta - 1e-9));
  const long cloud = per_species - 2 * per_side;
  if (cloud < 8)
    throw std::runtime_error("sph: sph_particles = " + std::to_string(cfg_.particles) +
                             " leaves " + std::to_string(cloud) +
                             " cloud particles per species after the boundary regions; "
                             "raise sph_particles or lower sph_boundary_depth");
  const double sigma_edge = cfg_.sigma_inf * std::tanh(cfg_.cloud_edge);
  const double m = 2.0 * sigma_edge / double(cloud);
  std::vector<double> z(static_cast<size_t>(per_species));
  std::vector<std::uint8_t> flag(z.size(), std::uint8_t(Flag::Cloud));
  std::vector<double> cloud_mass(z.size(), m);
  if (!cfg_.sqrt_density_placement) {
    for (long k = 0; k < cloud; ++k) {
      const double s = -sigma_edge + (double(k) + 0.5) * m;
      z[size_t(per_side + k)] = cfg_.z_inf * std::atanh(s / cfg_.sigma_inf);
    }
  } else {
    // spacing ~ rho^{-1/2}: uniform in the Gudermannian gd(x) = 2 atan(tanh(x/2)) = int sech,
    // x = z / z_inf; each particle carries the exact eq. (20) mass of its cell
    // sigma_inf [tanh(x_{k+1/2}) - tanh(x_{k-1/2})], cell edges midway in gd.
    const double g_edge = 2.0 * std::atan(std::tanh(0.5 * cfg_.cloud_edge));
    const double dg = 2.0 * g_edge / double(cloud);
    const auto x_of = [](double g) { return 2.0 * std::atanh(std::tan(0.5 * g)); };
    for (long k = 0; k < cloud; ++k) {
      const double g = -g_edge + (double(k) + 0.5) * dg;
      z[size_t(per_side + k)] = cfg_.z_inf * x_of(g);
      cloud_mass[size_t(per_side + k)] =
          cfg_.sigma_inf * (std::tanh(x_of(g + 0.5 * dg)) - std::tanh(x_of(g - 0.5 * dg)));
    }
  }
  const double spacing = z[size_t(per_side + cloud - 1)] - z[size_t(per_side + cloud - 2)];
  for (long j = 1; j <= per_side; ++j) {
    z[size_t(per_side + cloud - 1 + j)] = z[size_t(per_side + cloud - 1)] + double(j) * spacing;
    z[size_t(per_side - j)] = z[size_t(per_side)] - double(j) * spacing;
    flag[size_t(per_side + cloud - 1 + j)] = flag[size_t(per_side - j)] =
        std::uint8_t(Flag::Boundary);
  }
  n_.resize(z.size());
  i_.resize(z.size());
  for (size_t k = 0; k < z.size(); ++k) {
    n_.z[k] = i_.z[k] = z[k];
    // boundary particles carry the mass of eq. (20) over their spacing, so the density keeps
    // falling beyond the edge (a constant-mass continuation would put a flat density there
    // and the edge would fall in under gravity)
    const double c = std::cosh(z[k] / cfg_.z_inf);
    n_.mass[k] = is_cloud(flag[k]) ? cloud_mass[k] : cfg_.rho0 / (c * c) * spacing;
    n_.flag[k] = i_.flag[k] = flag[k];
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
  // energy equation: u of the isothermal layer's pressure p = a^2 rho, so the start is the
  // same equilibrium (p = (gamma - 1) rho u)
  if (cfg_.energy) {
    const double u0 = a * a / (cfg_.thermal.gamma - 1.0);
    std::fill(n_.u.begin(), n_.u.end(), u0);
    std::fill(n_.dudt.begin(), n_.dudt.end(), 0.0);
  }
  // the boundary ions are rebuilt at every evaluation (rebuild_boundary_ions)
  std::vector<char> keep(i_.size());
  for (size_t k = 0; k < i_.size(); ++k) keep[k] = is_cloud(i_.flag[k]);
  i_.keep_only(keep);
  boundary_ions_per_side_ = size_t(per_side);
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

void SphSolver::sort_species() {
  if (sorting_permutation(n_.z, perm_)) n_.permute(perm_, scratch_);
  if (sorting_permutation(i_.z, perm_)) i_.permute(perm_, scratch_);
}

// Boundary ions: boundary_ions_per_side_ particles (4 h deep) beyond the outermost ion on
// each side, at its own volume 1/n = h/eta (h of the last evaluation, so they move rigidly
// with it) or, sph_boundary_spacing = edge_pair, at the spacing of the two outermost ions;
// rebuilt at every evaluation after dropping the old ones and the bared ions. They complete
// the neighbour sets of the edge ions; their field is set by extrapolate_boundary_field,
// their drift linearly extrapolated (paper section 3); they never move (the next evaluation
// rebuilds them).
void SphSolver::rebuild_boundary_ions() {
  std::vector<char>& keep = keep_;
  keep.assign(i_.size(), 0);
  for (size_t k = 0; k < i_.size(); ++k)
    keep[k] = is_cloud(i_.flag[k]) || i_.flag[k] == std::uint8_t(Flag::Envelope);
  i_.keep_only(keep);
  if (i_.size() < 8) throw std::runtime_error("sph: fewer than 8 ions left in the layer");
  const size_t nb = boundary_ions_per_side_;
  i_.padded(nb, nb, padded_);
  std::swap(i_, padded_);
  const size_t lo = nb, hi = i_.size() - nb - 1;  // outermost cloud ions
  for (size_t j = 1; j <= nb; ++j) {
    for (size_t k : {lo - j, hi + j}) {
      const BoundaryRule r = boundary_rule(k);
      i_.z[k] = i_.z[r.edge] + r.j * r.spacing;
      i_.h[k] = i_.h[r.edge];
    }
  }
}

SphSolver::BoundaryRule SphSolver::boundary_rule(size_t k) const {
  const size_t nb = boundary_ions_per_side_, lo = nb, hi = i_.size() - nb - 1;
  BoundaryRule r;
  r.edge = k < lo ? lo : hi;
  r.j = k < lo ? double(lo - k) : double(k - hi);
  const long edge = long(r.edge);
  if (cfg_.boundary_pair_spacing) {
    // edge_pair: a close pair at the edge packs the boundary ions, raising the edge ion's n
    // and B, which drives it out faster the closer the pair (a runaway at N = 16000,
    // stability.md)
    const size_t inner = k < lo ? lo + 1 : hi - 1;
    r.spacing = i_.z[r.edge] - i_.z[inner];
    r.position = {{edge, long(inner)}, {1.0 + r.j, -r.j}};
  } else {  // edge_volume: rigidly with the edge ion (its h held)
    r.spacing = (k < lo ? -1.0 : 1.0) * i_.h[r.edge] / cfg_.eta;
    r.position = {{edge, edge}, {1.0, 0.0}};
  }
  r.envelope = cfg_.boundary_field == SphConfig::BoundaryField::Envelope;
  const double rho_edge = i_.rho_n[r.edge];
  r.field_scale = r.envelope ? 0.0
                  : cfg_.boundary_field == SphConfig::BoundaryField::Alpha && rho_edge > 0.0
                      ? std::sqrt(i_.rho_n[k] / rho_edge)  // B_g = B_e (rho_g/rho_e)^1/2
                      : 1.0;
  return r;
}

void SphSolver::extrapolate_boundary_field() {
  // Zero-gradient extrapolation: a boundary ion carries the field of the outermost cloud ion
  // on its side. It completes the edge ion's neighbour set without pushing it: the edge ion
  // drifts under the gradient of its inner neighbours only. (Extrapolations that let the field
  // fall beyond the edge, from the edge ions' own B or with B^2/rho kept, feed back on the
  // spacing of the edge ions: an edge ion that moves out sees a steeper gradient and runs
  // away, measured in docs/sph.md.)
  const size_t nb = boundary_ions_per_side_;
  const size_t lo = nb, hi = i_.size() - nb - 1;
  const double envelope_b = std::sqrt(2.0 * cfg_.alpha0 * kMu0) * cfg_.sound_speed;
  for (size_t j = 1; j <= nb; ++j) {
    for (size_t k : {lo - j, hi + j}) {
      const BoundaryRule r = boundary_rule(k);
      i_.B[k] = r.envelope ? envelope_b * std::sqrt(i_.rho_n[k])  // eqs. (20)-(21): B^2/2mu0 = alpha0 p
                           : i_.B[r.edge] * r.field_scale;
    }
  }
}

void SphSolver::compute_state() {
  sort_species();
  if (cfg_.energy) set_boundary_energy();
  compute_neutral_density();
  compute_ion_state();
  compute_neutral_forces();
  compute_timestep_terms();
  check_finite();
}

// Neutral density by summation with adaptive h (density.hpp).
void SphSolver::compute_neutral_density() {
  const SmoothingIteration it = density_and_smoothing_length(n_.z, n_.mass, n_.h, n_.rho,
                                                             cfg_.eta, cfg_.h_tolerance);
  if (!it.converged)
    throw std::runtime_error("sph: the neutral smoothing-length iteration did not converge (last "
                             "relative change " + fmt(it.max_rel_change) + ")");
}

// Everything on the ions for the current positions of both species (both sorted): cross
// smoothing lengths, bared and escaping ions, boundary ions, frozen field, neutral density at
// the ions, rho_i (eq. 2), masses (eq. 22), neutral velocity at the ions and the drift
// (eq. 24/23), ion velocity (eq. 26). The RKL2 stages call this alone (neutrals held).
void SphSolver::compute_ion_state() {
  // ions: smoothing length for the neutral neighbours; bared ions before the sums
  interpolate_smoothing_length(i_.z, n_.z, n_.h, i_.h_cross);
  // bared ions leave the layer (their flux is booked as escaped); envelope ions freeze in
  const EdgeEvents ev =
      classify_edge_ions(i_.z, i_.h_cross, n_.z, n_.flag, cfg_.edge_ions_escape, i_.flag);
  for (size_t k : ev.bared) {
    bared_.push_back({time(), steps_, i_.id[k], i_.z[k] * cfg_.code.length / cfg_.tilde.length});
    escaped_flux_ += i_.flux[k];
    ++escaped_;
  }
  entered_envelope_ += ev.envelope;
  // a quarter of the ions gone within one step is not diffusion but a step too long for the
  // drift (super-time-stepping stages far from the solution): stop and say so
  if (step_ions_ > 0 && double(escaped_ - step_escaped_) > 0.25 * double(step_ions_))
    throw StepTooLong(
        "sph: " + std::to_string(escaped_ - step_escaped_) + " of " + std::to_string(step_ions_) +
        " ions left the layer within one step (t~ = " + fmt(time()) + ", dt~ = " +
        fmt(step_dt_ * to_tilde_time_) + ", " + fmt(step_dt_ / terms_.diffusion) +
        " x the drift's explicit limit h^2/2D): the step is too long for the drift; lower "
        "sph_courant or use sph_timestep=diffusion");
  rebuild_boundary_ions();
  interpolate_smoothing_length(i_.z, n_.z, n_.h, i_.h_cross);
  // frozen-in field on the ions
  frozen_field(i_.z, i_.flux, i_.h, i_.number, i_.B, cfg_.eta, cfg_.h_tolerance);
  // neutral density at the ions, ion density eq. (2), ion masses eq. (22)
  // neutral density at the ions, and the eq. (26) first term (Shepard-normalised)
  neutral_density_and_velocity_at(i_.z, i_.h_cross, n_.z, n_.mass, n_.rho, n_.v, i_.rho_n,
                                  i_.v_neutral);
  for (size_t k = 0; k < i_.size(); ++k) {
    i_.rho_n[k] = std::max(i_.rho_n[k], rho_floor_);
    i_.rho_i[k] = ion_density(i_.rho_n[k], cfg_.ion_c, cfg_.ion_c_prime);
  }
  extrapolate_boundary_field();
  for (size_t k = 0; k < i_.size(); ++k)  // boundary ions: volume 1/n like the cloud ions
    if (!is_cloud(i_.flag[k])) i_.mass[k] = i_.rho_i[k] / i_.number[k];
  update_ion_masses(i_.z, i_.h, i_.rho_i, i_.mass, i_.rho_sum);
  // eq. (26) first term; drift eq. (24) or (23)
  drift_velocity(i_.z, i_.h, i_.mass, i_.rho_i, i_.B, i_.v, i_.rho_n, drift_inputs(), i_.vd);
  const bool ok_vd = extrapolate_from_cloud(i_.z, i_.flag, i_.vd);
  const bool ok_vn = extrapolate_from_cloud(i_.z, i_.flag, i_.v_neutral);
  if (!ok_vd || !ok_vn)
    throw std::runtime_error("sph: fewer than two cloud ions left on one side of the layer; "
                             "the boundary extrapolation has nothing to start from");
  for (size_t k = 0; k < i_.size(); ++k)
    i_.v[k] = i_.v_neutral[k] + (cfg_.drift && is_cloud(i_.flag[k]) ? i_.vd[k] : 0.0);  // (26)
}

DriftInputs SphSolver::drift_inputs() const {
  DriftInputs din;
  din.gamma_ad = cfg_.gamma_ad;
  din.mu0 = kMu0;
  din.formula = cfg_.drift_formula;
  din.viscosity = cfg_.ion_viscosity;
  din.signal_speed = cfg_.sound_speed;
  din.gradient_correction = cfg_.gradient_correction;
  return din;
}

// Neutral accelerations: drift at the neutrals (Neville), drag, pressure + viscosity, gravity
// eq. (25), boundary-neutral extrapolation.
void SphSolver::compute_neutral_forces() {
  const double a = cfg_.sound_speed;
  // neutrals: drift by Neville interpolation from the nearest ions, drag, pressure, gravity
  interpolate_from_nearest(n_.z, i_.z, i_.vd, cfg_.neville_points, n_.vd);
  for (size_t k = 0; k < n_.size(); ++k) {
    n_.rho_i[k] = ion_density(n_.rho[k], cfg_.ion_c, cfg_.ion_c_prime);
    n_.acc_drag[k] = cfg_.gamma_ad * n_.rho_i[k] * n_.vd[k];  // a_drag = gamma rho_i v_d
  }
  if (cfg_.energy) {  // p = (gamma - 1) rho u, symmetric form with du/dt (energy.hpp)
    ideal_gas_eos(n_.rho, n_.u, cfg_.thermal.gamma, p_, c_);
    pressure_energy_rates(n_.z, n_.v, n_.mass, n_.h, n_.rho, p_, c_, cfg_.viscosity,
                          n_.acc_pressure, n_.dudt);
  } else {
    pressure_acceleration(n_.z, n_.v, n_.mass, n_.h, n_.rho, a, cfg_.viscosity, n_.acc_pressure);
  }
  layer_gravity(n_.z, n_.mass, kG, n_.acc_gravity, n_.sigma);  // sigma also for the outputs
  if (!cfg_.gravity) std::fill(n_.acc_gravity.begin(), n_.acc_gravity.end(), 0.0);
  // boundary neutrals: pressure and drag of the outermost cloud neutral (constant) or the
  // paper's linear extrapolation; gravity is their own
  const int bn_order = cfg_.boundary_linear ? 1 : 0;
  if (cfg_.energy) {  // the forces' own accelerations, for the boundary work
    acc_free_.resize(n_.size());
    for (size_t k = 0; k < n_.size(); ++k) acc_free_[k] = n_.acc_pressure[k];
  }
  extrapolate_from_cloud(n_.z, n_.flag, n_.acc_pressure, bn_order);
  extrapolate_from_cloud(n_.z, n_.flag, n_.acc_drag, bn_order);
  for (size_t k = 0; k < n_.size(); ++k)
    n_.acc[k] = n_.acc_pressure[k] + n_.acc_drag[k] + n_.acc_gravity[k];
}

void SphSolver::compute_timestep_terms() {
  const double a = cfg_.sound_speed;
  // time-step terms, eq. (27) (+ the diffusion-mode limits)
  TimestepTerms t;
  t.paper_mode = cfg_.timestep == TimestepMode::Paper;
  for (size_t k = 0; k < n_.size(); ++k) {
    const double h = n_.h[k];
    if (n_.v[k] != 0.0) t.include(t.velocity, h / std::abs(n_.v[k]));
    t.include(t.sound, h / (cfg_.energy ? c_[k] : a));
  }
  // energy equation: the per-particle sound speed at the ions for the magnetosonic term
  if (cfg_.energy) interpolate_from_nearest(i_.z, n_.z, c_, cfg_.neville_points, c_ions_);
  for (size_t k = 0; k < i_.size(); ++k) {
    if (!is_cloud(i_.flag[k])) continue;
    const double h = std::min(i_.h[k], i_.h_cross[k]);
    const double B2 = i_.B[k] * i_.B[k];
    // rkl2: the drift part of eq. (26) is advanced by the RKL2 stages (bounded by the diffusion
    // limit), so only the neutral velocity at the ion limits the hydrodynamic step
    const double v_ion = cfg_.timestep == TimestepMode::Rkl2 ? i_.v_neutral[k] : i_.v[k];
    if (v_ion != 0.0) t.include(t.velocity, h / std::abs(v_ion));
    const double cs = cfg_.energy ? std::max(c_ions_[k], 0.0) : a;
    t.include(t.magnetosonic, i_.h_cross[k] / std::sqrt(cs * cs + B2 / (kMu0 * i_.rho_n[k])));
    if (cfg_.timestep == TimestepMode::Paper) {
      t.include(t.alfven_ion, h / std::sqrt(B2 / (kMu0 * i_.rho_i[k])));
    } else {
      if (cfg_.drift && B2 > 0.0) {
        const double D = B2 / (kMu0 * cfg_.gamma_ad * i_.rho_i[k] * i_.rho_n[k]);
        t.include(t.diffusion, h * h / (2.0 * D));
      }
    }
  }
  terms_ = t;
}

void SphSolver::check_finite() const {
  for (size_t k = 0; k < n_.size(); ++k)
    if (!std::isfinite(n_.z[k]) || !std::isfinite(n_.acc[k]) || !(n_.rho[k] > 0.0))
      throw std::runtime_error("sph: neutral particle " + std::to_string(n_.id[k]) +
                               " has a non-finite position, acceleration or density at step " +
                               std::to_string(steps_));
  for (size_t k = 0; k < i_.size(); ++k)
    if (!std::isfinite(i_.z[k]) || !std::isfinite(i_.B[k]) || !std::isfinite(i_.v[k]))
      throw std::runtime_error("sph: ion " + std::to_string(i_.id[k]) +
                               " has a non-finite position, field or velocity at step " +
                               std::to_string(steps_) + " (flag " +
                               std::to_string(int(i_.flag[k])) + ")");
}

double SphSolver::allowed_step(std::string* name) const {
  if (cfg_.timestep == TimestepMode::Rkl2 || cfg_.timestep == TimestepMode::Courant ||
      cfg_.timestep == TimestepMode::Implicit)
    return cfg_.courant * terms_.hydrodynamic(name);
  return cfg_.courant * terms_.smallest(name);
}

// rkl2 mode, the ambipolar operator: the ions move by their drift relative to the (held)
// neutrals, dz_a/dt = v_d,a(z), v_d from eq. (24)/(23) with B = Phi n frozen into the ions.
// This is the diffusion of B (physics.md eq. 4), parabolic, so RKL2 (Meyer, Balsara & Aslam
// 2014, eqs. 16-17) advances it over dt in s stages, stable for dt <= dt_e (s^2+s-2)/4 with
// dt_e = C h^2/(2D), the forward-Euler limit the diffusion mode uses. Every stage is a full
// compute_state at the stage positions (sort, h, frozen field, rho_i, masses eq. 22, drift),
// so edge classification and boundary ions follow the stages. The stage vector holds the
// non-boundary ions by id (a stage may re-sort them, and a bared ion leaves the set: its rate
// is zero from then on and it is not put back).
void SphSolver::drift_ions_rkl2(double dt) {
  // At most kRkl2MaxStages stages per RKL2 step: a longer drift step is split into m equal
  // RKL2 steps (stages ~ sqrt(dt), so m steps of dt/m cost sqrt(m) times the stages): the
  // stages of a very long super-step stray far from the solution in this nonlinear particle
  // problem (ions overshoot past the edge: alpha0 = 10, C x 0.01, N = 16000)
  const double dt_explicit = kRkl2ExplicitLimit * terms_.diffusion;
  const int s_full = rkl2::stages_for(dt, dt_explicit);
  const double ratio = double(s_full) / double(kRkl2MaxStages);
  int m = s_full > kRkl2MaxStages ? int(std::ceil(ratio * ratio)) : 1;
  // and no cloud ion drifts more than its smoothing length in one RKL2 step (the stages of a
  // step that moves ions past their neighbours stray: eps' = 0, alpha0 = 10, N = 16000)
  double reach = 0.0;  // max |v_d| dt / h
  for (size_t k = 0; k < i_.size(); ++k)
    if (is_cloud(i_.flag[k])) reach = std::max(reach, std::abs(i_.vd[k]) * dt / i_.h[k]);
  m = std::max(m, int(std::ceil(reach)));
  const int s = rkl2::stages_for(dt / m, dt_explicit);
  long max_id = 0;
  for (long id : i_.id) max_id = std::max(max_id, id);
  if (rkl2_slot_.size() < size_t(max_id + 1)) rkl2_slot_.resize(size_t(max_id + 1));
  std::fill(rkl2_slot_.begin(), rkl2_slot_.end(), -1L);
  rkl2_z_.clear();
  for (size_t k = 0; k < i_.size(); ++k) {
    if (i_.flag[k] == std::uint8_t(Flag::Boundary)) continue;
    rkl2_slot_[size_t(i_.id[k])] = long(rkl2_z_.size());
    rkl2_z_.push_back(i_.z[k]);
  }
  const auto rate_of_state = [&](std::vector<double>& out) {
    std::fill(out.begin(), out.end(), 0.0);
    for (size_t k = 0; k < i_.size(); ++k) {
      if (!is_cloud(i_.flag[k])) continue;  // boundary, bared and envelope ions do not drift
      out[size_t(rkl2_slot_[size_t(i_.id[k])])] = i_.vd[k];
    }
  };
  bool first = true;  // L(u^n): the state is already evaluated at u^n
  const auto L = [&](const std::vector<double>& y, std::vector<double>& out) {
    out.resize(y.size());
    if (!first) {
      for (size_t k = 0; k < i_.size(); ++k) {
        if (i_.flag[k] == std::uint8_t(Flag::Boundary)) continue;
        i_.z[k] = y[size_t(rkl2_slot_[size_t(i_.id[k])])];
      }
      // the neutrals are held over the drift: only the ion state changes
      if (sorting_permutation(i_.z, perm_)) i_.permute(perm_, scratch_);
      compute_ion_state();
    }
    first = false;
    rate_of_state(out);
  };
  for (int j = 0; j < m; ++j) rkl2::step(rkl2_z_, dt / m, s, L, rkl2_work_);
  for (size_t k = 0; k < i_.size(); ++k) {
    if (i_.flag[k] == std::uint8_t(Flag::Boundary)) continue;
    i_.z[k] = rkl2_z_[size_t(rkl2_slot_[size_t(i_.id[k])])];
  }
  rkl2_stages_ += long(m) * s;
}

// implicit mode: the ions' displacement over dt, eq. (26) with the drift implicit about the
// state of the step's start (implicit_drift.hpp): SBDF2 with the last step's rate (v_prev)
// and displacement (dz_prev); backward Euler where that history does not hold (below).
void SphSolver::drift_ions_implicit(double dt) {
  const size_t n = i_.size();
  implicit_active_.resize(n);
  for (size_t k = 0; k < n; ++k) implicit_active_[k] = cfg_.drift && is_cloud(i_.flag[k]) ? 1 : 0;
  // the same ions drifting in the same order as at the last step's start? Per ion: are its
  // neighbours (within the Jacobian's half-width, boundary ions aside) the same drifting ions
  // in the same order? Where not, the last step's rate is no history (a neighbour left or
  // changed its kind: its field jumps), and the row takes the linearised BDF2 form (with
  // C x 0.01 at N = 16000 the edge ions' drift rang and grew otherwise).
  bool same_ions = implicit_ids_.size() == n;
  for (size_t k = 0; k < n && same_ions; ++k)
    same_ions = implicit_ids_[k] == (implicit_active_[k] ? i_.id[k] : -1);
  implicit_history_ok_.assign(n, 1);
  if (!same_ions) {
    long max_id = 0;  // id -> index, then and now
    for (long id : i_.id) max_id = std::max(max_id, id);
    for (long id : implicit_ids_) max_id = std::max(max_id, id);
    implicit_prev_index_.assign(size_t(max_id + 1), -1);
    for (size_t k = 0; k < implicit_ids_.size(); ++k)
      if (implicit_ids_[k] >= 0) implicit_prev_index_[size_t(implicit_ids_[k])] = long(k);
    implicit_index_.assign(size_t(max_id + 1), -1);
    for (size_t k = 0; k < n; ++k)
      if (i_.id[k] >= 0) implicit_index_[size_t(i_.id[k])] = long(k);
    const long reach = std::max(implicit_.half_width(), 8);
    for (size_t k = 0; k < n; ++k) {
      if (!implicit_active_[k]) continue;
      const long pk = implicit_prev_index_[size_t(i_.id[k])];
      bool ok = pk >= 0;
      for (long j = -reach; j <= reach && ok; ++j) {
        // now: the ion j places away drifted j places away then; then: likewise now
        const long m = long(k) + j;
        if (m >= 0 && m < long(n) && i_.flag[size_t(m)] != std::uint8_t(Flag::Boundary)) {
          const long pm = implicit_active_[size_t(m)] ? implicit_prev_index_[size_t(i_.id[size_t(m)])] : -1;
          ok = pm >= 0 && pm - pk == j;
        }
        const long q = pk + j;
        if (ok && q >= 0 && q < long(implicit_ids_.size()) && implicit_ids_[size_t(q)] >= 0) {
          const long cq = implicit_index_[size_t(implicit_ids_[size_t(q)])];
          ok = cq >= 0 && cq - long(k) == j && implicit_active_[size_t(cq)];
        }
      }
      implicit_history_ok_[k] = ok ? 1 : 0;
    }
    implicit_.invalidate();  // a Jacobian of an earlier step serves only the same ions
    implicit_ids_.resize(n);
    for (size_t k = 0; k < n; ++k) implicit_ids_[k] = implicit_active_[k] ? i_.id[k] : -1;
  }
  // Backward Euler instead of SBDF2 on the first step and the first after another mode, and
  // after a step more than twice the last (variable-step BDF2 is zero-stable for
  // dt/dt_prev < 1 + 2^1/2 only: frames every few steps cut steps short)
  constexpr double kMaxStepRatio = 2.0;
  const bool bdf2 = implicit_history_ && cfg_.integrator == Integrator::Kdk && dt_prev_ > 0.0 &&
                    dt <= kMaxStepRatio * dt_prev_;
  const DriftInputs din = drift_inputs();
  // the field's and the positions' response, read only when J is assembled: cloud and
  // envelope ions their own Phi n and displacement; boundary ions as they are built
  // (boundary_rule): its position map, the edge ion's field times field_scale (envelope
  // mode: from rho_n alone, no response)
  if (implicit_.will_assemble(n, cfg_.jacobian_reuse)) {
    implicit_source_.resize(n);
    implicit_factor_.resize(n);
    implicit_position_.resize(n);
    for (size_t k = 0; k < n; ++k) {
      implicit_source_[k] = long(k);
      implicit_factor_[k] = i_.flux[k];
      implicit_position_[k] = {{long(k), long(k)}, {1.0, 0.0}};
      if (i_.flag[k] != std::uint8_t(Flag::Boundary)) continue;
      const BoundaryRule r = boundary_rule(k);
      implicit_position_[k] = r.position;
      implicit_source_[k] = long(r.edge);
      implicit_factor_[k] = i_.flux[r.edge] * r.field_scale;
    }
  }
  ImplicitDriftState st{&i_.z,    &i_.h,     &i_.flux,  &i_.B,
                        &i_.mass, &i_.rho_i, &i_.rho_n, &implicit_active_};
  st.field_source = &implicit_source_;
  st.field_factor = &implicit_factor_;
  st.position_map = &implicit_position_;
  if (!implicit_.step(st, din, dt, bdf2 ? dt / dt_prev_ : 0.0, i_.v, i_.v_prev, i_.dz_prev,
                      implicit_dz_, cfg_.jacobian_reuse, &implicit_history_ok_))
    throw StepTooLong("sph: the implicit drift's system is singular at t~ = " + fmt(time()) +
                      " (dt~ = " + fmt(dt * to_tilde_time_) + "): the step is too long for "
                      "its linearisation");
  i_.v_prev = i_.v;
  for (size_t k = 0; k < n; ++k) {
    i_.z[k] += implicit_dz_[k];
    i_.dz_prev[k] = implicit_dz_[k];
  }
}

// ---- energy equation (eq. 28) -----------------------------------------------------------
// u over dt: the adiabatic rate du/dt of the step's start (pressure_energy_rates, held), the
// net cooling Omega(rho, u_new) implicit per particle (energy.hpp, backward Euler, any dt), at
// the start's rho, rho_i and v_d. Ambipolar heating gamma_AD rho_i rho v_d^2 (W/m^3) from the
// neutral's own rho_i and v_d (zero with the drift off: the ions then do not slip). The
// radiated energy sum m Omega(u_new) dt is booked over every neutral.
void SphSolver::advance_internal_energy(double dt) {
  const CodeUnits& cu = cfg_.code;
  const thermal::ThermalConfig& tc = cfg_.thermal;
  const double cv = tc.specific_heat_v();
  const double u_unit = cu.velocity * cu.velocity, omega_unit = u_unit / cu.time;
  const double rho_unit = cu.density;
  ad_w_m3_.assign(n_.size(), 0.0);
  if (tc.ad && cfg_.drift) {
    const double gad = cfg_.gamma_ad * cu.gamma_ad;  // m^3 kg^-1 s^-1
    for (size_t k = 0; k < n_.size(); ++k)
      ad_w_m3_[k] = thermal::ad_heating_si(gad, n_.rho_i[k] * rho_unit, n_.rho[k] * rho_unit,
                                           n_.vd[k] * cu.velocity);
  }
  const bool any = tc.line || tc.gas_grain || tc.cr || (tc.ad && cfg_.drift);
  const auto omega = [&](size_t k, double rho, double u) {
    if (!any) return 0.0;
    return thermal::net_cooling_per_mass(rho * rho_unit, u * u_unit / cv, ad_w_m3_[k], tc) /
           omega_unit;
  };
  implicit_thermal_update(n_.u, n_.dudt, n_.rho, dt, omega, 1e-12 * n_.u[0] + 1e-300);
  if (any) {
    double r = 0.0;
    for (size_t k = 0; k < n_.size(); ++k) r += n_.mass[k] * omega(k, n_.rho[k], n_.u[k]);
    radiated_ += r * dt;
  }
}

// Boundary neutrals: u of the outermost cloud neutral on their side (constant extrapolation,
// as their accelerations by default), set after every sort; the change it makes to sum m u is
// booked as boundary work.
void SphSolver::set_boundary_energy() {
  scratch_.assign(n_.u.begin(), n_.u.end());
  extrapolate_from_cloud(n_.z, n_.flag, n_.u, 0);
  for (size_t k = 0; k < n_.size(); ++k)
    if (!is_cloud(n_.flag[k])) boundary_work_ += n_.mass[k] * (n_.u[k] - scratch_[k]);
}

double SphSolver::temperature_of(double u) const {
  return u * cfg_.code.velocity * cfg_.code.velocity / cfg_.thermal.specific_heat_v();
}

LayerEnergy SphSolver::layer_energy(bool cloud_only) const {
  LayerEnergy e;
  for (size_t k = 0; k < n_.size(); ++k) {
    if (cloud_only && !is_cloud(n_.flag[k])) continue;
    e.kinetic += 0.5 * n_.mass[k] * n_.v[k] * n_.v[k];
    e.thermal += n_.mass[k] * (cfg_.energy ? n_.u[k]
                                           : cfg_.sound_speed * cfg_.sound_speed /
                                                 (cfg_.thermal.gamma - 1.0));
  }
  // W = pi G sum_a sum_b m_a m_b |z_a - z_b| = 2 pi G sum_b m_b (z_b M_<b - S_<b), z sorted
  std::vector<size_t> order(n_.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  if (!std::is_sorted(n_.z.begin(), n_.z.end()))
    std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return n_.z[x] < n_.z[y]; });
  double M = 0.0, S = 0.0, W = 0.0;
  for (size_t k : order) {
    W += n_.mass[k] * (n_.z[k] * M - S);
    M += n_.mass[k];
    S += n_.mass[k] * n_.z[k];
  }
  e.gravitational = cfg_.gravity ? 2.0 * si::pi * kG * W : 0.0;
  for (size_t b = 0; b < i_.size(); ++b)
    if (i_.flag[b] != std::uint8_t(Flag::Boundary))
      e.magnetic += i_.B[b] * i_.B[b] / (2.0 * kMu0) * i_.mass[b] / i_.rho_i[b];
  return e;
}

// Thermal fields at points of neutral density rho, temperature T, ion density rho_i and drift
// v_d (code units but T in K), as fd_thermal outputs them: the rates by term (W/m^3), Field's
// isobaric criterion with the magnetic force held fixed along the isobar (Gamma_AD / rho ~
// rho^{-5/2}, as fd_thermal), the flag and the growth time (yr).
void SphSolver::thermal_fields(const std::vector<double>& rho, const std::vector<double>& T,
                               const std::vector<double>& rho_i, const std::vector<double>& vd,
                               std::vector<std::pair<std::string, std::vector<double>>>& out) const {
  const CodeUnits& cu = cfg_.code;
  const thermal::ThermalConfig& tc = cfg_.thermal;
  const size_t n = rho.size();
  std::vector<double> line(n), gd(n), cr(n), ad(n), crit(n), unstable(n), growth(n);
  const double gad = cfg_.gamma_ad * cu.gamma_ad;
  for (size_t k = 0; k < n; ++k) {
    const double r = rho[k] * cu.density;
    const double a = (tc.ad && cfg_.drift)
                         ? thermal::ad_heating_si(gad, rho_i[k] * cu.density, r, vd[k] * cu.velocity)
                         : 0.0;
    const thermal::Rates rt = thermal::rates(r, T[k], a, tc);
    line[k] = rt.line, gd[k] = rt.gas_grain, cr[k] = rt.cr, ad[k] = rt.ad;
    const double base = ion_density(r / cu.density, cfg_.ion_c, cfg_.ion_c_prime) * r;
    auto om = [&](double rr, double tt) {
      const double ri = ion_density(rr / cu.density, cfg_.ion_c, cfg_.ion_c_prime) * rr;
      return thermal::net_cooling_per_mass(rr, tt, a * base / ri, tc);
    };
    crit[k] = thermal::isobaric_criterion(om, r, T[k]);
    unstable[k] = crit[k] < 0.0 ? 1.0 : 0.0;
    const double g = thermal::isobaric_growth_time(om, r, T[k], tc.specific_heat_p());
    growth[k] = std::isfinite(g) ? g / si::yr : 0.0;
  }
  out = {{"T_K", T},           {"Lambda_line_W_m3", line}, {"Lambda_gd_W_m3", gd},
         {"Gamma_CR_W_m3", cr}, {"Gamma_AD_W_m3", ad},      {"criterion", crit},
         {"unstable", unstable}, {"growth_time_yr", growth}};
}

double SphSolver::step(double dt_max) {
  std::string name;
  double dt = allowed_step(&name);
  limiter_ = name;
  step_escaped_ = escaped_;  // for the escape guard in compute_ion_state
  step_ions_ = 0;
  for (auto f : i_.flag) step_ions_ += is_cloud(f);
  if (dt_max < dt) dt = dt_max, limiter_ = name + " (shortened to the output time)";
  step_dt_ = dt;
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::runtime_error("sph: the time step is " + fmt(dt) + " (limited by " + name + ")");
  // the explicit drift's step against its limit h^2/2D, at the state it starts from (rkl2
  // sub-steps the drift, so its ratio does not count)
  if (cfg_.drift && cfg_.timestep != TimestepMode::Rkl2 &&
      cfg_.timestep != TimestepMode::Implicit && std::isfinite(terms_.diffusion))
    max_diffusion_ratio_ = std::max(max_diffusion_ratio_, dt / terms_.diffusion);
  if (cfg_.energy) {  // boundary work: the start velocity and assigned-minus-force acceleration
    long max_id = 0;
    for (long id : n_.id) max_id = std::max(max_id, id);
    bw_v_.assign(size_t(max_id + 1), 0.0);
    bw_d_.assign(size_t(max_id + 1), 0.0);
    for (size_t k = 0; k < n_.size(); ++k) {
      if (is_cloud(n_.flag[k])) continue;
      bw_v_[size_t(n_.id[k])] = n_.v[k];
      bw_d_[size_t(n_.id[k])] = n_.acc[k] - n_.acc_gravity[k] - acc_free_[k];
    }
  }
  if (cfg_.timestep == TimestepMode::Rkl2) {
    // Lie splitting: (1) hydrodynamics over dt, kick-drift-kick neutrals, the ions carried by
    // the neutral velocity at the ions (eq. 26 first term, AB2; v_prev holds its last value);
    // (2) the ambipolar drift over dt by RKL2 with the neutrals held; the closing evaluation
    // gives the accelerations of the next step.
    for (size_t k = 0; k < n_.size(); ++k) n_.v_half[k] = n_.v[k] + 0.5 * dt * n_.acc[k];
    drift(n_.z, n_.v_half, dt);
    if (cfg_.energy) advance_internal_energy(dt);  // rates of the step's start
    if (cfg_.integrator == Integrator::Kdk) drift_ab2(i_.z, i_.v_neutral, i_.v_prev, dt, dt_prev_);
    else drift(i_.z, i_.v_neutral, dt);
    i_.v_prev = i_.v_neutral;
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
    if (cfg_.drift) {
      // the ion state at the carried positions starts the drift; the neutral forces are
      // evaluated once, after it
      sort_species();
      compute_neutral_density();
      compute_ion_state();
      drift_ions_rkl2(dt);
    }
    compute_state();
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
  } else if (cfg_.timestep == TimestepMode::Implicit) {
    // kick-drift-kick neutrals; the ions by SBDF2 with the drift's Jacobian J implicit
    // (drift_ions_implicit, implicit_drift.hpp; backward Euler where there is no history),
    // eq. (26)'s carry by the neutral velocity at the ions in the explicit part
    for (size_t k = 0; k < n_.size(); ++k) n_.v_half[k] = n_.v[k] + 0.5 * dt * n_.acc[k];
    drift(n_.z, n_.v_half, dt);
    if (cfg_.energy) advance_internal_energy(dt);  // rates of the step's start
    drift_ions_implicit(dt);
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
    compute_state();
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
  } else if (cfg_.integrator == Integrator::Kdk) {
    // kick-drift-kick for the neutrals; Adams-Bashforth 2 for the ion positions
    for (size_t k = 0; k < n_.size(); ++k) n_.v_half[k] = n_.v[k] + 0.5 * dt * n_.acc[k];
    drift(n_.z, n_.v_half, dt);
    if (cfg_.energy) advance_internal_energy(dt);  // rates of the step's start
    drift_ab2(i_.z, i_.v, i_.v_prev, dt, dt_prev_);
    i_.v_prev = i_.v;
    // predicted full-step velocity for the velocity-dependent terms (viscosity, eq. 26)
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
    compute_state();  // sorts every array, v_half included
    for (size_t k = 0; k < n_.size(); ++k) n_.v[k] = n_.v_half[k] + 0.5 * dt * n_.acc[k];
  } else {
    kick(n_.v, n_.acc, dt);
    drift(n_.z, n_.v, dt);
    if (cfg_.energy) advance_internal_energy(dt);
    i_.v_prev = i_.v;
    drift(i_.z, i_.v, dt);
    compute_state();
  }
  if (cfg_.energy) {
    // kinetic work of the boundary's assigned accelerations: m vbar dt (d_n + d_n+1)/2
    // (kick-drift-kick) or m vbar dt d_n (simple), vbar = (v_n + v_n+1)/2
    const bool kdk = cfg_.timestep == TimestepMode::Rkl2 ||
                     cfg_.timestep == TimestepMode::Implicit || cfg_.integrator == Integrator::Kdk;
    for (size_t k = 0; k < n_.size(); ++k) {
      if (is_cloud(n_.flag[k])) continue;
      const size_t id = size_t(n_.id[k]);
      const double d_end = n_.acc[k] - n_.acc_gravity[k] - acc_free_[k];
      const double vbar = 0.5 * (bw_v_[id] + n_.v[k]);
      boundary_work_ += n_.mass[k] * vbar * dt * (kdk ? 0.5 * (bw_d_[id] + d_end) : bw_d_[id]);
    }
  }
  implicit_history_ = cfg_.timestep == TimestepMode::Implicit;  // dz_prev, v_prev hold its data
  t_ += dt;
  dt_prev_ = dt;
  ++steps_;
  return dt;
}

void SphSolver::advance_to(double t_tilde) {
  const double target = t_tilde / to_tilde_time_;
  while (t_ < target * (1.0 - 1e-14)) {
    if (steps_ >= cfg_.max_steps) {
      std::string name;
      allowed_step(&name);
      throw std::runtime_error("sph: reached sph_max_steps = " + std::to_string(cfg_.max_steps) +
                               " at t~ = " + fmt(time()) + "; the step is limited by " + name +
                               " (sph_timestep=diffusion removes the ion Alfven limit)");
    }
    if (steps_ % 256 == 0) {  // predicted cost: stop early with the cause rather than grind
      std::string name;
      const double dt = allowed_step(&name);
      const double needed = (target - t_) / dt;
      if (double(steps_) + needed > 1.05 * double(cfg_.max_steps))
        throw std::runtime_error("sph: reaching t~ = " + fmt(t_tilde) + " needs about " +
                                 fmt(double(steps_) + needed) + " steps, more than sph_max_steps = " +
                                 std::to_string(cfg_.max_steps) + "; the step is limited by " +
                                 name + " (dt = " + fmt(dt * to_tilde_time_) + " t~)");
    }
    if (cfg_.timestep != TimestepMode::Rkl2 && cfg_.timestep != TimestepMode::Implicit) {
      step(target - t_);
    } else {  // a step that loses a quarter of the ions is retried with half the step
      saved_n_ = n_, saved_i_ = i_;
      const long escaped0 = escaped_, envelope0 = entered_envelope_;
      const size_t bared0 = bared_.size();
      const double escaped_flux0 = escaped_flux_, radiated0 = radiated_, work0 = boundary_work_;
      const TimestepTerms terms0 = terms_;
      double dt_cap = target - t_;
      for (int attempt = 0;; ++attempt) {
        try {
          step(dt_cap);
          break;
        } catch (const StepTooLong&) {
          if (attempt >= 10) throw;
          n_ = saved_n_, i_ = saved_i_;
          escaped_ = escaped0, entered_envelope_ = envelope0, bared_.resize(bared0);
          escaped_flux_ = escaped_flux0, radiated_ = radiated0, boundary_work_ = work0;
          terms_ = terms0;
          implicit_.invalidate();
          dt_cap = 0.5 * step_dt_;
          ++rejected_steps_;
        }
      }
    }
    report_progress(time());
    // an unstable ambipolar step shows as B overshooting back and forth, more every step
    oscillation_.observe(i_.id, i_.B, i_.flag);
    if (oscillation_.unstable()) throw std::runtime_error(oscillation_message());
    // a collapsing step is a failing run: stop with the cause instead of grinding on
    std::string name;
    const double dt_now = allowed_step(&name);
    if (dt_first_ <= 0.0) dt_first_ = dt_now;
    if (dt_now < cfg_.min_dt_ratio * dt_first_) {
      const double rho_c = central_density() * cfg_.code.density / cfg_.tilde.density;
      std::string cause;
      if (max_diffusion_ratio_ > 1.0) {
        cause = "; the drift was stepped at up to " + fmt(max_diffusion_ratio_) +
                " x its explicit limit h^2/2D: the ambipolar term is unstable, use "
                "sph_timestep=implicit, rkl2 or diffusion";
      } else if (std::abs(rho_c / rho_c_first_ - 1.0) > 0.01) {
        cause = ": the layer is collapsing (see docs/sph.md)";
      } else {  // not the layer: name the particle that sets the step
        size_t fastest = 0;
        double rate = -1.0;
        for (size_t k = 0; k < i_.size(); ++k)
          if (is_cloud(i_.flag[k]) && std::abs(i_.v[k]) / i_.h[k] > rate)
            rate = std::abs(i_.v[k]) / i_.h[k], fastest = k;
        const double to_z = cfg_.code.length / cfg_.tilde.length;
        cause = " (unchanged): not a collapse; the fastest ion, " +
                std::to_string(i_.id[fastest]) + " (cloud ion " +
                std::to_string(cloud_rank_from_edge(i_.id[fastest])) +
                " from the layer's edge) at z~ = " + fmt(i_.z[fastest] * to_z) +
                ", drifts at " + fmt(std::abs(i_.v[fastest]) / cfg_.sound_speed) +
                " a (the neutrals end at z~ = +-" +
                fmt(std::max(std::abs(n_.z.front()), std::abs(n_.z.back())) * to_z) + ")";
      }
      throw std::runtime_error(
          "sph: the time step fell to " + fmt(dt_now * to_tilde_time_) + " t~, " +
          fmt(dt_now / dt_first_) + " of the first step (sph_min_dt_ratio = " +
          fmt(cfg_.min_dt_ratio) + "), limited by " + name + ", at t~ = " + fmt(time()) +
          " after " + std::to_string(steps_) + " steps; central density " + fmt(rho_c_first_) +
          " -> " + fmt(rho_c) + " (tilde)" + cause);
    }
  }
}

// Place of a cloud ion: 1 for the outermost cloud ion on its side, 2 for the next, ...
long SphSolver::cloud_rank_from_edge(long id) const {
  long below = 0, cloud = 0;
  for (size_t k = 0; k < i_.size(); ++k) {
    if (!is_cloud(i_.flag[k])) continue;
    ++cloud;
    if (i_.id[k] == id) below = cloud;
  }
  return below > 0 ? std::min(below, cloud - below + 1) : -1;
}

// The unstable-step stop: the ion, its growth and what the step was against the drift's
// explicit limit. The implicit and rkl2 drifts have no such limit, so there the cause is the
// hydrodynamic step or the discretisation; next to the edge (within the boundary ions' depth
// in cloud ions) the edge treatment is named as well (docs/stability.md).
std::string SphSolver::oscillation_message() const {
  const long id = oscillation_.ion();
  const long rank = cloud_rank_from_edge(id);
  const std::string place =
      rank > 0 ? "; ion " + std::to_string(id) + " is cloud ion " + std::to_string(rank) +
                     " from the layer's edge"
               : "";
  const bool near_edge = rank > 0 && rank <= long(boundary_ions_per_side_);
  const std::string edge =
      near_edge ? "; next to the edge: if that does not help, the edge treatment "
                  "(sph_edge_ions, sph_boundary_field, sph_boundary_spacing; docs/stability.md)"
                : "";
  std::string cause;
  if (max_diffusion_ratio_ > 1.0) {
    cause = "the drift was stepped at up to " + fmt(max_diffusion_ratio_) +
            " x its explicit limit h^2/2D: use sph_timestep=implicit, rkl2 or diffusion" + place;
  } else if (cfg_.timestep == TimestepMode::Implicit || cfg_.timestep == TimestepMode::Rkl2) {
    const bool kept_jacobian = cfg_.timestep == TimestepMode::Implicit && cfg_.jacobian_reuse > 1;
    cause = std::string("the drift is ") +
            (cfg_.timestep == TimestepMode::Implicit ? "implicit" : "super-time-stepped") +
            " (no h^2/2D limit), so the hydrodynamic step (sph_courant = " + fmt(cfg_.courant) +
            ") or the discretisation rings: lower sph_courant" +
            (kept_jacobian ? " or take a fresh drift Jacobian every step (sph_jacobian_reuse = 1; "
                             "now " + std::to_string(cfg_.jacobian_reuse) + ")"
                           : std::string()) +
            place + edge;
  } else {
    cause = "the drift kept within its limit, so the hydrodynamic step (sph_courant = " +
            fmt(cfg_.courant) + ") is beyond the neutrals' leapfrog limit: lower sph_courant" +
            place + edge;
  }
  return "sph: unstable step at t~ = " + fmt(time()) + " (step " + std::to_string(steps_) +
         "): the field of ion " + std::to_string(id) + " has overshot back and forth " +
         std::to_string(oscillation_.steps()) + " steps in a row, growing x" +
         fmt(oscillation_.growth()) + " (last change " + fmt(oscillation_.relative_change()) +
         " of B); " + cause;
}

double SphSolver::neutral_mass() const {
  double s = 0.0;
  for (double m : n_.mass) s += m;
  return s;
}

double SphSolver::flux_integral() const {
  double s = 0.0;
  for (size_t b = 0; b < i_.size(); ++b)
    if (i_.flag[b] != std::uint8_t(Flag::Boundary)) s += i_.mass[b] * i_.B[b] / i_.rho_i[b];
  return s;
}

double SphSolver::flux_carried() const {
  double s = 0.0;
  for (double f : i_.flux) s += f;
  return s;
}

double SphSolver::centre_of_mass() const {
  double s = 0.0, m = 0.0;
  for (size_t k = 0; k < n_.size(); ++k) s += n_.mass[k] * n_.z[k], m += n_.mass[k];
  return s / m;
}

double SphSolver::central_density() const {
  std::vector<double> x{0.0}, hx, out;
  interpolate_smoothing_length(x, n_.z, n_.h, hx);
  density_at(x, hx, n_.z, n_.mass, out);
  return out[0];
}

double SphSolver::central_field() const {
  std::vector<double> x{0.0}, out;
  interpolate_from_nearest(x, i_.z, i_.B, std::max(2, cfg_.neville_points), out);
  return out[0];
}

Profile SphSolver::profile() const {
  const CodeUnits& c = cfg_.code;
  const TildeUnits& u = cfg_.tilde;
  Profile p;
  p.t_tilde = time();
  for (size_t k = 0; k < i_.size(); ++k) {
    if (i_.flag[k] == std::uint8_t(Flag::Boundary) || i_.z[k] < 0.0) continue;
    p.z.push_back(i_.z[k] * c.length / u.length);
    p.rho.push_back(i_.rho_n[k] * c.density / u.density);
    p.B.push_back(i_.B[k] * c.B / u.B);
    p.vd.push_back(i_.vd[k] * c.velocity / u.vd);
    p.v.push_back(i_.v_neutral[k] * c.velocity / u.velocity);
  }
  // sigma~ at the ions from the neutrals' cumulative surface density
  std::vector<double> zn, sn;
  for (size_t k = 0; k < n_.size(); ++k)
    if (n_.z[k] >= 0.0) zn.push_back(n_.z[k] * c.length / u.length), sn.push_back(n_.sigma[k]);
  for (double z : p.z) {
    double s = 0.0;
    if (!zn.empty()) {
      const size_t j = size_t(std::lower_bound(zn.begin(), zn.end(), z) - zn.begin());
      if (j == 0) s = sn.front() * z / zn.front();
      else if (j >= zn.size()) s = sn.back();
      else s = sn[j - 1] + (sn[j] - sn[j - 1]) * (z - zn[j - 1]) / (zn[j] - zn[j - 1]);
    }
    p.sigma.push_back(s / cfg_.sigma_inf);
  }
  if (cfg_.energy) {
    // the thermal fields at the profile's ions: T from the neutrals' u (Neville, as B to the
    // neutrals), the rates at the ion's neutral density, rho_i and drift
    std::vector<double> zi, rn, ri, vdi, Tn(n_.size()), Ti;
    for (size_t k = 0; k < i_.size(); ++k) {
      if (i_.flag[k] == std::uint8_t(Flag::Boundary) || i_.z[k] < 0.0) continue;
      zi.push_back(i_.z[k]), rn.push_back(i_.rho_n[k]), ri.push_back(i_.rho_i[k]);
      vdi.push_back(cfg_.drift && is_cloud(i_.flag[k]) ? i_.vd[k] : 0.0);
    }
    for (size_t k = 0; k < n_.size(); ++k) Tn[k] = temperature_of(n_.u[k]);
    interpolate_from_nearest(zi, n_.z, Tn, cfg_.neville_points, Ti);
    thermal_fields(rn, Ti, ri, vdi, p.extra);
  }
  return p;
}

Diagnostics SphSolver::diagnostics() const {
  const CodeUnits& c = cfg_.code;
  const TildeUnits& u = cfg_.tilde;
  Diagnostics d;
  d.steps = steps_;
  d.dt = dt_prev_ * to_tilde_time_;
  d.limiter = limiter_.empty() ? std::string("none yet") : limiter_;
  long bared_now = 0;
  for (auto f : i_.flag) bared_now += (f == std::uint8_t(Flag::Bared));
  const double to_sigma = 1.0 / cfg_.sigma_inf;
  const double flux_unit = c.B * c.length / (u.B * u.length);  // code flux -> B~ z~
  d.values = {
      {"neutral_mass", neutral_mass() * to_sigma},
      {"flux", flux_integral() * flux_unit},
      {"flux_carried", flux_carried() * flux_unit},
      {"flux_escaped", escaped_flux_ * flux_unit},
      {"bared", double(bared_now)},
      {"bared_events", double(bared_.size())},
      {"escaped", double(escaped_)},
      {"envelope", double(entered_envelope_)},
      {"com_z", centre_of_mass() * c.length / u.length},
      {"rho_c", central_density() * c.density / u.density},
      {"B_c", central_field() * c.B / u.B},
      {"dt_velocity", cfg_.courant * terms_.velocity * to_tilde_time_},
      {"dt_alfven_ion", cfg_.courant * terms_.alfven_ion * to_tilde_time_},
      {"dt_sound", cfg_.courant * terms_.sound * to_tilde_time_},
      {"dt_magnetosonic", cfg_.courant * terms_.magnetosonic * to_tilde_time_},
      {"dt_diffusion", cfg_.courant * terms_.diffusion * to_tilde_time_},
      {"rkl2_stages", double(rkl2_stages_)},  // rkl2 mode: drift stages over all steps
      {"rejected_steps", double(rejected_steps_)},  // rkl2 steps retried with half the step
  };
  if (cfg_.energy) {
    // energies per area in units of sigma_inf a^2 (code), all neutrals and non-boundary ions;
    // energy_balance = E_total + radiated - boundary_work is constant for an exact scheme
    const double e_unit = 1.0 / (cfg_.sigma_inf * cfg_.sound_speed * cfg_.sound_speed);
    const LayerEnergy e = layer_energy(false);
    std::vector<double> zero{0.0}, hx, Tc, Tn(n_.size());
    for (size_t k = 0; k < n_.size(); ++k) Tn[k] = temperature_of(n_.u[k]);
    interpolate_from_nearest(zero, n_.z, Tn, cfg_.neville_points, Tc);
    double T_min = 0, T_max = 0;
    bool first = true;
    for (size_t k = 0; k < n_.size(); ++k) {
      if (!is_cloud(n_.flag[k])) continue;
      T_min = first ? Tn[k] : std::min(T_min, Tn[k]);
      T_max = first ? Tn[k] : std::max(T_max, Tn[k]);
      first = false;
    }
    Profile f;  // only its extra fields
    thermal_fields(n_.rho, Tn, n_.rho_i, n_.vd, f.extra);
    const std::vector<double>& flags = *f.field("unstable");
    double unstable = 0;
    for (size_t k = 0; k < n_.size(); ++k)
      if (is_cloud(n_.flag[k]) && flags[k] > 0.5) ++unstable;
    d.values.insert(d.values.end(),
                    {{"T_c", Tc[0]},
                     {"T_min", T_min},
                     {"T_max", T_max},
                     {"unstable_neutrals_in_cloud", unstable},
                     {"E_kinetic", e.kinetic * e_unit},
                     {"E_thermal", e.thermal * e_unit},
                     {"E_grav", e.gravitational * e_unit},
                     {"E_magnetic", e.magnetic * e_unit},
                     {"E_total", e.total() * e_unit},
                     {"radiated", radiated_ * e_unit},
                     {"boundary_work", boundary_work_ * e_unit},
                     {"energy_balance", (e.total() + radiated_ - boundary_work_) * e_unit}});
  }
  return d;
}

namespace {
ParticleTable make_table(size_t n) {
  ParticleTable t;
  for (auto* a : {&t.z, &t.rho, &t.B, &t.vd, &t.v, &t.mass, &t.h, &t.rho_i}) a->resize(n);
  t.flag.resize(n);
  t.id.resize(n);
  return t;
}
}  // namespace

ParticleTable SphSolver::neutral_table() const {
  const CodeUnits& c = cfg_.code;
  std::vector<double> B;
  interpolate_from_nearest(n_.z, i_.z, i_.B, cfg_.neville_points, B);
  ParticleTable t =
      table_in_tilde_units({n_.z, n_.rho, B, n_.vd, n_.v, n_.mass, n_.h, n_.rho_i, n_.flag, n_.id});
  if (cfg_.energy) {
    std::vector<double> T(n_.size()), u(n_.size());
    for (size_t k = 0; k < n_.size(); ++k)
      T[k] = temperature_of(n_.u[k]), u[k] = n_.u[k] * c.velocity * c.velocity;
    thermal_fields(n_.rho, T, n_.rho_i, n_.vd, t.extra);
    t.extra.insert(t.extra.begin() + 1, {"u_J_kg", u});
  }
  return t;
}

ParticleTable SphSolver::ion_table() const {
  return table_in_tilde_units(
      {i_.z, i_.rho_n, i_.B, i_.vd, i_.v, i_.mass, i_.h, i_.rho_i, i_.flag, i_.id});
}

// one species' columns (code units) as a table: z, rho, B, v_d, v, h tilde; mass / sigma_inf;
// rho_i SI
ParticleTable SphSolver::table_in_tilde_units(const TableColumns& in) const {
  const CodeUnits& c = cfg_.code;
  const TildeUnits& u = cfg_.tilde;
  const size_t n = in.z.size();
  ParticleTable t = make_table(n);
  for (size_t k = 0; k < n; ++k) {
    t.z[k] = in.z[k] * c.length / u.length;
    t.rho[k] = in.rho[k] * c.density / u.density;
    t.B[k] = in.B[k] * c.B / u.B;
    t.vd[k] = in.vd[k] * c.velocity / u.vd;
    t.v[k] = in.v[k] * c.velocity / u.velocity;
    t.mass[k] = in.mass[k] / cfg_.sigma_inf;
    t.h[k] = in.h[k] * c.length / u.length;
    t.rho_i[k] = in.rho_i[k] * c.density;
    t.flag[k] = int(in.flag[k]);
    t.id[k] = in.id[k];
  }
  return t;
}

}  // namespace adl::sph

namespace adl::sph {
namespace {
// Every array of the two species, by name: the state a bit-identical restart needs.
template <class F>
void for_each_array(Neutrals& n, Ions& i, F&& f) {
  f("n_z", n.z), f("n_v", n.v), f("n_v_half", n.v_half), f("n_mass", n.mass), f("n_h", n.h);
  f("n_rho", n.rho), f("n_acc", n.acc), f("n_acc_pressure", n.acc_pressure);
  f("n_acc_drag", n.acc_drag), f("n_acc_gravity", n.acc_gravity), f("n_sigma", n.sigma);
  f("n_vd", n.vd), f("n_rho_i", n.rho_i), f("n_B", n.B);
  f("i_z", i.z), f("i_v", i.v), f("i_v_prev", i.v_prev), f("i_mass", i.mass), f("i_h", i.h);
  f("i_number", i.number), f("i_flux", i.flux), f("i_B", i.B), f("i_h_cross", i.h_cross);
  f("i_rho_n", i.rho_n), f("i_rho_i", i.rho_i), f("i_rho_sum", i.rho_sum);
  f("i_v_neutral", i.v_neutral), f("i_vd", i.vd), f("i_dz_prev", i.dz_prev);
}
template <class T>
std::vector<double> as_doubles(const std::vector<T>& v) {
  return std::vector<double>(v.begin(), v.end());
}
template <class T>
void from_doubles(const std::vector<double>& d, std::vector<T>& v) {
  v.assign(d.size(), T{});
  for (size_t k = 0; k < d.size(); ++k) v[k] = T(d[k]);
}
}  // namespace

SolverState SphSolver::snapshot() const {
  SolverState st;
  st.solver = name();
  st.units = "code units: [l] = 200 AU, [t] = 1e3 yr, G = mu0 = 1 (n_: neutrals, i_: ions)";
  auto& self = const_cast<SphSolver&>(*this);  // for_each_array only reads here
  for_each_array(self.n_, self.i_, [&](const char* key, std::vector<double>& v) {
    st.arrays.emplace_back(key, v);
  });
  st.arrays.emplace_back("n_flag", as_doubles(n_.flag));
  st.arrays.emplace_back("n_id", as_doubles(n_.id));
  st.arrays.emplace_back("i_flag", as_doubles(i_.flag));
  st.arrays.emplace_back("i_id", as_doubles(i_.id));
  st.arrays.emplace_back("implicit_jacobian", implicit_.saved());  // implicit mode's kept J
  st.arrays.emplace_back("implicit_ids", std::vector<double>(implicit_ids_.begin(), implicit_ids_.end()));
  std::vector<double> bared;
  for (const auto& e : bared_) bared.insert(bared.end(), {e.t_tilde, double(e.step), double(e.id), e.z_tilde});
  st.arrays.emplace_back("bared_events", bared);
  if (cfg_.energy) {  // energy equation: u, its rate and the boundary's force accelerations
    st.arrays.emplace_back("n_u", n_.u);
    st.arrays.emplace_back("n_dudt", n_.dudt);
    st.arrays.emplace_back("energy_acc_free", acc_free_);
    st.arrays.emplace_back("energy_scalars", std::vector<double>{radiated_, boundary_work_});
  }
  st.scalars = {{"t_code", t_},
                {"dt_prev", dt_prev_},
                {"steps", double(steps_)},
                {"relax_steps", double(relax_steps_)},
                {"dt_first", dt_first_},
                {"rho_c_first", rho_c_first_},
                {"to_tilde_time", to_tilde_time_},
                {"escaped", double(escaped_)},
                {"entered_envelope", double(entered_envelope_)},
                {"escaped_flux", escaped_flux_},
                {"rho_floor", rho_floor_},
                {"particles", double(cfg_.particles)},
                {"alpha0", cfg_.alpha0},
                {"term_velocity", terms_.velocity},
                {"term_alfven_ion", terms_.alfven_ion},
                {"term_sound", terms_.sound},
                {"term_magnetosonic", terms_.magnetosonic},
                {"term_diffusion", terms_.diffusion},
                {"term_paper_mode", terms_.paper_mode ? 1.0 : 0.0},
                {"implicit_history", implicit_history_ ? 1.0 : 0.0}};
  return st;
}

void SphSolver::restore(const SolverState& st) {
  if (st.solver != name())
    throw std::runtime_error("snapshot is of solver '" + st.solver + "', not 'sph'");
  if (st.scalar("particles") != double(cfg_.particles) || st.scalar("alpha0") != cfg_.alpha0)
    throw std::runtime_error("sph snapshot was made with sph_particles = " +
                             std::to_string(long(st.scalar("particles"))) +
                             " and another alpha0; set them to match");
  for_each_array(n_, i_, [&](const char* key, std::vector<double>& v) { v = st.array(key); });
  from_doubles(st.array("n_flag"), n_.flag);
  from_doubles(st.array("n_id"), n_.id);
  from_doubles(st.array("i_flag"), i_.flag);
  from_doubles(st.array("i_id"), i_.id);
  const size_t nn = n_.z.size(), ni = i_.z.size();
  bool sizes_ok = n_.flag.size() == nn && n_.id.size() == nn && i_.flag.size() == ni && i_.id.size() == ni;
  for_each_array(n_, i_, [&](const char* key, std::vector<double>& v) {
    sizes_ok = sizes_ok && v.size() == (key[0] == 'n' ? nn : ni);
    for (double x : v)
      if (!std::isfinite(x)) sizes_ok = false;
  });
  if (!sizes_ok)
    throw std::runtime_error("sph snapshot arrays have inconsistent sizes or non-finite values (corrupt file?)");
  if (cfg_.energy) {
    n_.u = st.array("n_u");  // throws, naming it, for an isothermal snapshot
    n_.dudt = st.array("n_dudt");
    acc_free_ = st.array("energy_acc_free");
    const auto& es = st.array("energy_scalars");
    if (n_.u.size() != nn || n_.dudt.size() != nn || acc_free_.size() != nn || es.size() != 2)
      throw std::runtime_error("sph snapshot energy arrays have inconsistent sizes");
    radiated_ = es[0], boundary_work_ = es[1];
  }
  const auto& bared = st.array("bared_events");
  bared_.clear();
  for (size_t k = 0; k + 4 <= bared.size(); k += 4)
    bared_.push_back({bared[k], long(bared[k + 1]), long(bared[k + 2]), bared[k + 3]});
  t_ = st.scalar("t_code");
  dt_prev_ = st.scalar("dt_prev");
  steps_ = long(st.scalar("steps"));
  relax_steps_ = long(st.scalar("relax_steps"));
  dt_first_ = st.scalar("dt_first");
  rho_c_first_ = st.scalar("rho_c_first");
  to_tilde_time_ = st.scalar("to_tilde_time");
  escaped_ = long(st.scalar("escaped"));
  entered_envelope_ = long(st.scalar("entered_envelope"));
  escaped_flux_ = st.scalar("escaped_flux");
  rho_floor_ = st.scalar("rho_floor");
  terms_.velocity = st.scalar("term_velocity");
  terms_.alfven_ion = st.scalar("term_alfven_ion");
  terms_.sound = st.scalar("term_sound");
  terms_.magnetosonic = st.scalar("term_magnetosonic");
  terms_.diffusion = st.scalar("term_diffusion");
  terms_.paper_mode = st.scalar("term_paper_mode") != 0.0;
  implicit_history_ = st.scalar("implicit_history") != 0.0;
  if (!implicit_.restore(st.array("implicit_jacobian")))
    throw std::runtime_error("sph snapshot: the array 'implicit_jacobian' is malformed");
  from_doubles(st.array("implicit_ids"), implicit_ids_);
}

std::vector<std::string> SphSolver::update_parameters(const Params& p,
                                                      const std::vector<std::string>& changed) {
  const SphConfig fresh = SphConfig::from(p);
  std::vector<std::string> not_applied;
  const double gamma_now = cfg_.thermal.gamma;  // gamma_adiabatic acts on restart only
  for (const auto& name : changed) {
    if (name == "gamma_ad") cfg_.gamma_ad = fresh.gamma_ad;
    else if (name == "ion_c") cfg_.ion_c = fresh.ion_c;
    else if (name == "ion_c_prime") cfg_.ion_c_prime = fresh.ion_c_prime;
    else if (name == "sph_courant") cfg_.courant = fresh.courant;
    else if (name == "sph_drift") cfg_.drift = fresh.drift;
    else if (name == "sph_gravity") cfg_.gravity = fresh.gravity;
    else if (name == "sph_drift_formula") cfg_.drift_formula = fresh.drift_formula;
    else if (name == "sph_av_alpha" || name == "sph_av_beta") cfg_.viscosity = fresh.viscosity;
    else if (name == "sph_ion_av_alpha" || name == "sph_ion_av_beta") cfg_.ion_viscosity = fresh.ion_viscosity;
    else if (name == "sph_max_steps") cfg_.max_steps = fresh.max_steps;
    else if (name == "sph_jacobian_reuse") cfg_.jacobian_reuse = fresh.jacobian_reuse;
    else if (name == "sph_threads") set_particle_threads(cfg_.threads = fresh.threads);
    else if (name != "energy_equation" && name != "gamma_adiabatic" && find_param(name) &&
             find_param(name)->group == "thermal" && cfg_.energy)
      cfg_.thermal = fresh.thermal, cfg_.thermal.gamma = gamma_now;  // cooling terms at once
    else not_applied.push_back(name);
  }
  if (!changed.empty()) implicit_.invalidate();  // the drift's Jacobian is of the old values
  // The t~ clock keeps the units of the run's start (to_tilde_time_ is not changed), so a
  // change of gamma_ad or ion_c speeds the diffusion up in physical time, as it should.
  return not_applied;
}

}  // namespace adl::sph
