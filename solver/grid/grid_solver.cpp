#include "solver/grid/grid_solver.hpp"
#include "solver/numerics/step_schedule.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/numerics/grid_map.hpp"
#include "solver/physics/layer.hpp"

namespace adl {
namespace {
constexpr int kBand = 3;                     // half-width of the Jacobian in interleaved order
constexpr int kColours = 2 * kBand + 1;      // columns this far apart share a perturbation
constexpr int kEasyIterations = 4;           // Newton iterations below which the step may grow
constexpr int kHardIterations = 8;           // ... above which the next step shrinks
constexpr double kJacobianStep = 1e-7;       // relative perturbation of the Jacobian columns
constexpr double kNewtonTol = 1e-11;         // relative update of Phi and of the cell widths
constexpr int kNewtonMaxIter = 16;
constexpr double kMaxChange = 0.5;          // Newton damping: largest relative change
constexpr int kMaxHalvings = 30;
constexpr double kSmallestStep = 1e-6;       // steps below this fraction of dt_max fail

// 1 - tanh(x) without cancellation.
double one_minus_tanh(double x) { return 2.0 * std::exp(-2.0 * x) / (1.0 + std::exp(-2.0 * x)); }
}  // namespace

GridConfig GridConfig::from(const Params& p) {
  GridConfig c;
  const TildeUnits u = p.tilde_units();
  c.alpha0 = p.real("alpha0");
  c.eps = u.eps_tilde;
  c.points = static_cast<int>(p.integer("grid_points"));
  c.edge = p.choice_as<GridEdge>("grid_edge");
  c.zmax_zinf = p.real("grid_zmax");
  c.edge_zinf = p.real("grid_edge_zinf");
  c.dt_max = p.real("grid_dt_max");
  c.viscosity = p.real("grid_viscosity");
  c.viscosity_linear = p.real("grid_viscosity_linear");
  c.drift = p.boolean("grid_drift");
  c.time_ratio = u.dyn_time / u.time * p.real("grid_time_ratio_scale");
  return c;
}

GridSolver::GridSolver(const GridConfig& cfg) : cfg_(cfg), n_(size_t(std::max(cfg.points, 0))) {
  if (n_ < 4) throw std::invalid_argument("grid: need at least 4 grid points");
  if (!(cfg_.time_ratio > 0.0)) throw std::invalid_argument("grid: time ratio must be > 0");
  if (!(cfg_.dt_max > 0.0)) throw std::invalid_argument("grid: dt_max must be > 0");
  r2_ = cfg_.time_ratio * cfg_.time_ratio;
  const double zinf = layer::z_inf_tilde(cfg_.alpha0);
  const bool surface = cfg_.edge == GridEdge::Surface;
  // Nodes x_i = z0/z_inf: the quasi-static solver's map (Surface, last node at zmax, edge
  // at s = 1) or the same map ending at the edge node (Truncated, uniform for x_edge <= 6).
  const GridMap map(surface ? cfg_.zmax_zinf : cfg_.edge_zinf);
  const double dxi = surface ? 1.0 / double(n_ - 1) : 1.0 / double(n_);
  std::vector<double> x(n_ + 1);
  for (size_t i = 0; i <= n_; ++i) x[i] = map.x(dxi * double(i));  // x[n]: Truncated edge
  s_.resize(n_);
  q_.resize(n_);
  ds_.resize(n_);
  vol_.resize(n_);
  s_face_.resize(n_);
  for (size_t i = 0; i < n_; ++i) {
    s_[i] = std::tanh(x[i]);
    const double c = std::cosh(x[i]);
    q_[i] = 1.0 / (c * c);  // 1 - s^2 = sech^2 x, exact
  }
  for (size_t i = 0; i + 1 < n_; ++i)
    ds_[i] = std::sinh(x[i + 1] - x[i]) / (std::cosh(x[i]) * std::cosh(x[i + 1]));
  double q_edge = 0.0;
  if (surface) {
    ds_[n_ - 1] = one_minus_tanh(x[n_ - 1]);
  } else {
    ds_[n_ - 1] = std::sinh(x[n_] - x[n_ - 1]) / (std::cosh(x[n_ - 1]) * std::cosh(x[n_]));
    const double c = std::cosh(x[n_]);
    q_edge = 1.0 / (c * c);
  }
  vol_[0] = 0.5 * ds_[0];
  for (size_t i = 1; i < n_; ++i) vol_[i] = 0.5 * (ds_[i - 1] + ds_[i]);
  for (size_t i = 0; i < n_; ++i) s_face_[i] = s_[i] + 0.5 * ds_[i];

  // Edge node: initial state held (Truncated; Closed holds its total pressure only, the
  // weight of the envelope 1 - s_edge^2 of eq. 11) or B = rho = P = 0 (Surface).
  rho_edge_ = q_edge / zinf;
  B_edge_ = std::sqrt(cfg_.alpha0 * rho_edge_);
  P_edge_ = q_edge;
  set_edge_coefficient();

  // Initial state, eqs. (20)-(21): rho = q/(1+alpha0), B^2 = alpha0 rho at the nodes, and
  // face heights summed from dz = vol/rho, so that the discrete total pressure P_i = q_i is
  // exactly hydrostatic: (q_{i+1} - q_i)/ds_i = -(s_i + s_{i+1}) = -2 s_face.
  z_.resize(n_);
  v_.assign(n_, 0.0);
  phi_.resize(n_);
  double z = 0.0;
  for (size_t i = 0; i < n_; ++i) {
    const double rho = q_[i] / zinf;
    phi_[i] = std::sqrt(cfg_.alpha0 / rho);
    z += vol_[i] / rho;
    z_[i] = z;
    v_[i] = cfg_.initial_kick * s_face_[i] / cfg_.time_ratio;  // kick in dynamical units
  }
  z_initial_ = z_;
  z_prev_ = z_;
  v_prev_ = v_;
  phi_prev_ = phi_;
  for (auto* w : {&rhs_z_, &rhs_v_, &rhs_phi_, &rho_w_, &B_w_, &P_w_, &K_w_, &vel_w_, &Q_w_})
    w->assign(n_, 0.0);
  for (auto* w : {&u_, &u_pert_, &R_, &R_pert_, &delta_}) w->assign(2 * n_, 0.0);
  jac_.resize(2 * n_, kBand, kBand);
}

void GridSolver::set_edge_coefficient() {
  K_edge_ = (cfg_.drift && rho_edge_ > 0.0)
                ? B_edge_ * B_edge_ / layer::drift_denominator(rho_edge_, cfg_.eps)
                : 0.0;
}

double GridSolver::cell_width(const std::vector<double>& u, size_t i) const {
  return u[2 * i + 1] - (i > 0 ? u[2 * i - 1] : 0.0);
}

bool GridSolver::residual(const std::vector<double>& u, std::vector<double>& R) {
  const size_t n = n_;
  for (size_t i = 0; i < n; ++i) {
    const double width = cell_width(u, i);
    if (!(width > 0.0)) return false;
    const double rho = vol_[i] / width;  // eq. (12)
    const double B = u[2 * i] * rho;
    rho_w_[i] = rho;
    B_w_[i] = B;
    P_w_[i] = rho + B * B;  // gas + magnetic pressure, tilde units
    K_w_[i] = cfg_.drift ? B * B / layer::drift_denominator(rho, cfg_.eps) : 0.0;
    vel_w_[i] = (c0_ * u[2 * i + 1] - rhs_z_[i]) / dt_;  // BDF2: v = dz/dt~ at face i
  }
  for (size_t i = 0; i < n; ++i) {
    // Velocity jump across the node's cell, dynamical units (dz/dtau).
    const double dv = cfg_.time_ratio * (vel_w_[i] - (i > 0 ? vel_w_[i - 1] : 0.0));
    // Artificial viscosity: quadratic in compression (von Neumann-Richtmyer, O(width^2) where
    // the flow is smooth) plus an optional linear bulk term (a = 1 in dynamical units).
    const double compression = std::min(dv, 0.0);
    Q_w_[i] = rho_w_[i] * (cfg_.viscosity * compression * compression - cfg_.viscosity_linear * dv);
  }
  double F_left = 0.0;  // mid-plane: no flux (symmetry)
  const bool closed = cfg_.edge == GridEdge::Closed;
  for (size_t i = 0; i < n; ++i) {
    const bool inner = i + 1 < n;
    const double B_right = inner ? B_w_[i + 1] : B_edge_;
    const double K_right = inner ? K_w_[i + 1] : K_edge_;
    // Flux transport, eq. (10): F = K dB/ds at the faces, K averaged (as in FdSolver);
    // the closed edge passes none (dB/ds = 0 beyond the last node)
    const double F_right =
        inner || !closed ? 0.5 * (K_w_[i] + K_right) * (B_right - B_w_[i]) / ds_[i] : 0.0;
    R[2 * i] = c0_ * u[2 * i] - rhs_phi_[i] - dt_ * (F_right - F_left) / vol_[i];
    F_left = F_right;
    // Momentum of face i, eq. (13), in dynamical units.
    const double P_right = inner ? P_w_[i + 1] + Q_w_[i + 1] : P_edge_;
    const double accel = -2.0 * s_face_[i] - (P_right - P_w_[i] - Q_w_[i]) / ds_[i];
    R[2 * i + 1] = r2_ * (c0_ * vel_w_[i] - rhs_v_[i]) / dt_ - accel;
  }
  return true;
}

// Jacobian by finite differences, kColours residual evaluations: columns j with the same
// j mod kColours touch disjoint rows (the band has half-width kBand).
bool GridSolver::build_jacobian() {
  const size_t m = 2 * n_;
  jac_.set_zero();
  for (int colour = 0; colour < kColours; ++colour) {
    u_pert_ = u_;
    for (size_t j = size_t(colour); j < m; j += kColours) {
      const double scale = (j % 2 == 0) ? std::abs(u_[j]) : cell_width(u_, j / 2);
      delta_[j] = kJacobianStep * std::max(scale, 1e-300);
      u_pert_[j] += delta_[j];
    }
    if (!residual(u_pert_, R_pert_)) return false;  // a perturbation inverted a cell
    for (size_t j = size_t(colour); j < m; j += kColours) {
      const size_t lo = j >= size_t(kBand) ? j - kBand : 0;
      const size_t hi = std::min(m - 1, j + kBand);
      for (size_t i = lo; i <= hi; ++i) jac_.at(i, j) = (R_pert_[i] - R_[i]) / delta_[j];
    }
  }
  return true;
}

void GridSolver::step(double dt_try, bool end_of_interval) {
  const size_t n = n_;
  // A step this small (except the last piece before an output time) means the run would crawl.
  const double smallest = end_of_interval ? 0.0 : kSmallestStep * cfg_.dt_max;
  for (int attempt = 0; attempt <= kMaxHalvings; ++attempt, dt_try *= 0.5) {
    if (dt_try < smallest) break;
    dt_ = dt_try;
    // Variable-step BDF2 (first step: implicit Euler).
    double c1 = 1.0, c2 = 0.0, w = 0.0;
    c0_ = 1.0;
    if (steps_ > 0 && history_valid_) {
      w = dt_ / dt_prev_;
      c0_ = (1.0 + 2.0 * w) / (1.0 + w);
      c1 = 1.0 + w;
      c2 = w * w / (1.0 + w);
    }
    for (size_t i = 0; i < n; ++i) {
      rhs_z_[i] = c1 * z_[i] - c2 * z_prev_[i];
      rhs_v_[i] = c1 * v_[i] - c2 * v_prev_[i];
      rhs_phi_[i] = c1 * phi_[i] - c2 * phi_prev_[i];
      // Predictor: linear extrapolation of the last two states.
      u_[2 * i] = phi_[i] + w * (phi_[i] - phi_prev_[i]);
      if (!(u_[2 * i] > 0.5 * phi_[i])) u_[2 * i] = phi_[i];
      u_[2 * i + 1] = z_[i] + dt_ * v_[i];
    }
    bool converged = false, failed = false;
    last_iterations_ = 0;
    for (int it = 0; it < kNewtonMaxIter && !converged && !failed; ++it) {
      ++newton_total_;
      ++last_iterations_;
      if (!residual(u_, R_)) {
        failed = true;
        break;
      }
      if (!build_jacobian()) {
        failed = true;
        break;
      }
      for (size_t k = 0; k < 2 * n; ++k) R_[k] = -R_[k];
      if (!jac_.solve_in_place(R_)) {
        failed = true;
        break;
      }
      double worst = 0.0;
      for (size_t i = 0; i < n; ++i) {
        const double dphi = R_[2 * i], dz = R_[2 * i + 1];
        if (!std::isfinite(dphi) || !std::isfinite(dz)) failed = true;
        worst = std::max(worst, std::abs(dphi) / u_[2 * i]);
        worst = std::max(worst, std::abs(dz) / cell_width(u_, i));
      }
      if (failed) break;
      // Damped update: no cell width and no Phi changes by more than kMaxChange of itself.
      double change = 0.0;
      for (size_t i = 0; i < n; ++i) {
        const double d_width = R_[2 * i + 1] - (i > 0 ? R_[2 * i - 1] : 0.0);
        change = std::max(change, std::abs(d_width) / cell_width(u_, i));
        change = std::max(change, std::abs(R_[2 * i]) / u_[2 * i]);
      }
      const double damping = change > kMaxChange ? kMaxChange / change : 1.0;
      for (size_t i = 0; i < n; ++i) {
        u_[2 * i] += damping * R_[2 * i];
        u_[2 * i + 1] += damping * R_[2 * i + 1];
      }
      converged = damping == 1.0 && worst < kNewtonTol;
    }
    if (!converged) continue;
    for (size_t i = 0; i < n; ++i) {
      const double z_new = u_[2 * i + 1];
      const double v_new = (c0_ * z_new - rhs_z_[i]) / dt_;
      z_prev_[i] = z_[i];
      v_prev_[i] = v_[i];
      phi_prev_[i] = phi_[i];
      z_[i] = z_new;
      v_[i] = v_new;
      phi_[i] = u_[2 * i];
    }
    t_ += dt_;
    dt_prev_ = dt_;
    ++steps_;
    history_valid_ = true;
    return;
  }
  char message[256];
  std::snprintf(message, sizeof message,
                "grid: the time step collapsed at t~ = %.9g (Newton fails down to steps of %.3g "
                "t~); try a smaller grid_dt_max, a larger grid_viscosity or other grid_points",
                t_, dt_);
  throw std::runtime_error(message);
}

void GridSolver::check_reachable(double t_target) const {
  StepSchedule::check_budget("grid", t_, t_target, steps_, cfg_.dt_max, "grid_dt_max");
}

void GridSolver::advance_to(double t_target) {
  check_reachable(t_target);
  while (!StepSchedule::reached(t_, t_target)) {
    // Step control by the Newton iteration count (no error estimate: dt_max sets the accuracy).
    double growth = StepSchedule::kGrowth;
    if (last_iterations_ > kEasyIterations) growth = last_iterations_ > kHardIterations ? 0.7 : 1.0;
    bool end_of_interval = false;
    const double dt = StepSchedule::next(t_, t_target, steps_, dt_prev_, cfg_.dt_max, growth,
                                         &end_of_interval);
    step(dt, end_of_interval);
    t_ = StepSchedule::snap(t_, t_target);
    report_progress(t_);
  }
}

double GridSolver::flux() const {
  double f = 0.0;
  for (size_t i = 0; i < n_; ++i) f += phi_[i] * vol_[i];
  return f;
}

double GridSolver::kinetic_energy() const {
  double e = 0.0;
  for (size_t i = 0; i < n_; ++i) {
    const double v_dyn = cfg_.time_ratio * v_[i];  // dz/dtau
    e += 0.5 * ds_[i] * v_dyn * v_dyn;
  }
  return e;
}

double GridSolver::energy() const {
  double e = kinetic_energy();
  for (size_t i = 0; i < n_; ++i) {
    const double width = z_[i] - (i > 0 ? z_[i - 1] : 0.0);
    const double rho = vol_[i] / width;
    const double B = phi_[i] * rho;
    e += vol_[i] * (std::log(rho) + B * B / rho);  // thermal (isothermal) + magnetic
    e += 2.0 * s_face_[i] * ds_[i] * z_[i];        // gravity of the sheet, eq. (11)
  }
  return e + P_edge_ * z_[n_ - 1];  // work against the held edge pressure
}

double GridSolver::max_displacement() const {
  double d = 0.0;
  for (size_t i = 0; i < n_; ++i) d = std::max(d, std::abs(z_[i] - z_initial_[i]));
  return d;
}

Profile GridSolver::profile() const {
  const size_t n = n_;
  Profile p;
  p.t_tilde = t_;
  p.sigma = s_;
  p.z.resize(n);
  p.rho.resize(n);
  p.B.resize(n);
  p.vd.assign(n, 0.0);
  p.v.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double z_in = i > 0 ? z_[i - 1] : 0.0, v_in = i > 0 ? v_[i - 1] : 0.0;
    p.rho[i] = vol_[i] / (z_[i] - z_in);
    p.B[i] = phi_[i] * p.rho[i];
    // Node between its faces, linear in s: s_i - s_face_in = ds_{i-1}/2.
    const double f = i > 0 ? 0.5 * ds_[i - 1] / vol_[i] : 0.0;
    p.z[i] = z_in + f * (z_[i] - z_in);
    p.v[i] = v_in + f * (v_[i] - v_in);
  }
  // v_d = -(1/D) dB^2/ds, eq. (19): centred difference on the (non-uniform) nodes, the
  // edge node as the outer neighbour of the last one (closed: the last node's own field).
  const double B_beyond = cfg_.edge == GridEdge::Closed ? p.B[n - 1] : B_edge_;
  for (size_t i = 1; i < n; ++i) {
    const double B_out = i + 1 < n ? p.B[i + 1] : B_beyond;
    const double s_out = i + 1 < n ? s_[i + 1] : s_[i] + ds_[i];
    const double dB2 = B_out * B_out - p.B[i - 1] * p.B[i - 1];
    p.vd[i] = -dB2 / (s_out - s_[i - 1]) / layer::drift_denominator(p.rho[i], cfg_.eps);
  }
  return p;
}

Diagnostics GridSolver::diagnostics() const {
  Diagnostics d;
  d.steps = steps_;
  d.dt = dt_prev_;
  d.limiter = dt_prev_ >= cfg_.dt_max ? "grid_dt_max" : "growth from the first step";
  const Profile p = profile();
  double z_half = 0.0, v_max = 0.0;
  const double half = 0.5 * p.rho[0];
  for (size_t i = 1; i < p.size(); ++i)
    if (p.rho[i] <= half) {
      const double f = (p.rho[i - 1] - half) / (p.rho[i - 1] - p.rho[i]);
      z_half = p.z[i - 1] + f * (p.z[i] - p.z[i - 1]);
      break;
    }
  for (double v : v_) v_max = std::max(v_max, std::abs(v));
  d.values = {{"B_c", p.B[0]},
              {"rho_c", p.rho[0]},
              {"flux", flux()},
              {"z_half", z_half},
              {"z_edge", z_[n_ - 1]},
              {"energy", energy()},
              {"kinetic_energy", kinetic_energy()},
              {"v_max", v_max},
              {"newton_iterations", double(newton_total_)}};
  return d;
}

SolverState GridSolver::snapshot() const {
  SolverState st;
  st.solver = name();
  st.units = "tilde units (paper eq. 15): z~ and v~ at the faces, phi = B~/rho~ at the nodes";
  st.arrays = {{"z", z_},           {"v", v_},           {"phi", phi_},
               {"z_prev", z_prev_}, {"v_prev", v_prev_}, {"phi_prev", phi_prev_},
               {"z_initial", z_initial_}};
  st.scalars = {{"t_tilde", t_},
                {"dt_prev", dt_prev_},
                {"steps", double(steps_)},
                {"newton_total", double(newton_total_)},
                {"last_iterations", double(last_iterations_)},
                {"history_valid", history_valid_ ? 1.0 : 0.0},
                {"points", double(n_)},
                {"edge", double(int(cfg_.edge))},  // 0 surface, 1 truncated, 2 closed
                {"alpha0", cfg_.alpha0},
                {"zmax_zinf", cfg_.zmax_zinf},
                {"edge_zinf", cfg_.edge_zinf},
                {"eps", cfg_.eps},
                {"dt_max", cfg_.dt_max},
                {"viscosity", cfg_.viscosity},
                {"viscosity_linear", cfg_.viscosity_linear},
                {"drift", cfg_.drift ? 1.0 : 0.0},
                {"time_ratio", cfg_.time_ratio}};
  return st;
}

void GridSolver::restore(const SolverState& st) {
  if (st.solver != name())
    throw std::runtime_error("snapshot is of solver '" + st.solver + "', not 'grid'");
  if (st.scalar("points") != double(n_))
    throw std::runtime_error("grid snapshot has " + std::to_string(st.scalar("points")) +
                             " points but the solver has " + std::to_string(n_) +
                             " (set grid_points to match)");
  const bool cut = cfg_.edge != GridEdge::Surface;
  if (st.scalar("edge") != double(int(cfg_.edge)) || st.scalar("alpha0") != cfg_.alpha0 ||
      (cut ? st.scalar("edge_zinf") != cfg_.edge_zinf : st.scalar("zmax_zinf") != cfg_.zmax_zinf))
    throw std::runtime_error(
        "grid snapshot was made with another alpha0, grid_edge, grid_zmax or grid_edge_zinf");
  const char* names[] = {"z", "v", "phi", "z_prev", "v_prev", "phi_prev", "z_initial"};
  std::vector<double>* targets[] = {&z_, &v_, &phi_, &z_prev_, &v_prev_, &phi_prev_, &z_initial_};
  for (int k = 0; k < 7; ++k) {
    const auto& a = st.array(names[k]);
    if (a.size() != n_)
      throw std::runtime_error(std::string("grid snapshot array '") + names[k] +
                               "' has the wrong length (corrupt file?)");
    for (double x : a)
      if (!std::isfinite(x))
        throw std::runtime_error(std::string("grid snapshot array '") + names[k] +
                                 "' holds a non-finite value (corrupt file?)");
  }
  // every scalar checked before anything is changed
  const double t = st.real("t_tilde", 0.0, kMaxRestoredTime);
  const double dt_prev = st.real("dt_prev", 0.0, kMaxRestoredTime);
  const long steps = st.integer("steps", 0, kMaxRestoredCount);
  const long newton_total = st.integer("newton_total", 0, kMaxRestoredCount);
  const int last_iterations = int(st.integer("last_iterations", 0, 1L << 30));
  const bool history_valid = st.flag("history_valid");
  const double eps = st.real("eps", 0.0, kMaxRestoredReal);
  const double dt_max = st.real("dt_max", 0.0, kMaxRestoredTime);
  const double viscosity = st.real("viscosity", 0.0, kMaxRestoredReal);
  const double viscosity_linear = st.real("viscosity_linear", 0.0, kMaxRestoredReal);
  const bool drift = st.flag("drift");
  const double time_ratio = st.real("time_ratio", 0.0, kMaxRestoredReal);
  for (int k = 0; k < 7; ++k) *targets[k] = st.array(names[k]);
  t_ = t;
  dt_prev_ = dt_prev;
  steps_ = steps;
  newton_total_ = newton_total;
  last_iterations_ = last_iterations;
  history_valid_ = history_valid;
  cfg_.eps = eps;
  cfg_.dt_max = dt_max;
  cfg_.viscosity = viscosity;
  cfg_.viscosity_linear = viscosity_linear;
  cfg_.drift = drift;
  cfg_.time_ratio = time_ratio;
  r2_ = cfg_.time_ratio * cfg_.time_ratio;
  set_edge_coefficient();
}

void GridSolver::update_parameters(const Params& p, const std::vector<std::string>& names) {
  for (const auto& name : names) {
    if (name == "ion_c_prime") {
      cfg_.eps = p.tilde_units().eps_tilde;
    } else if (name == "grid_dt_max") {
      cfg_.dt_max = p.real(name);
    } else if (name == "grid_viscosity") {
      cfg_.viscosity = p.real(name);
    } else if (name == "grid_viscosity_linear") {
      cfg_.viscosity_linear = p.real(name);
    } else if (name == "grid_drift") {
      cfg_.drift = p.boolean(name);
    } else if (name == "grid_time_ratio_scale") {
      const TildeUnits u = p.tilde_units();
      cfg_.time_ratio = u.dyn_time / u.time * p.real(name);
      r2_ = cfg_.time_ratio * cfg_.time_ratio;
    } else {
      throw_not_mid_run(name, this->name());
    }
    // A change of the right-hand side restarts BDF2 with one implicit Euler step.
    if (name != "grid_dt_max") history_valid_ = false;
  }
  set_edge_coefficient();
}

}  // namespace adl
