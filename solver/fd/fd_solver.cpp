#include "solver/fd/fd_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/numerics/grid_map.hpp"
#include "solver/numerics/tridiagonal.hpp"
#include "solver/physics/layer.hpp"
#include "solver/numerics/step_schedule.hpp"

namespace adl {
namespace {
constexpr double kNewtonTol = 1e-13;     // relative update of Phi
constexpr int kNewtonMaxIter = 30;
constexpr int kMaxHalvings = 40;
}  // namespace

FdConfig FdConfig::from(const Params& p) {
  FdConfig c;
  c.alpha0 = p.real("alpha0");
  c.eps = p.tilde_units().eps_tilde;
  c.points = static_cast<int>(p.integer("fd_points"));
  c.zmax_zinf = p.real("fd_zmax");
  c.dt_max = p.real("fd_dt_max");
  return c;
}

FdSolver::FdSolver(const FdConfig& cfg) : cfg_(cfg), n_(static_cast<size_t>(cfg.points)) {
  if (n_ < 4) throw std::invalid_argument("fd: need at least 4 grid points");
  const double zinf = layer::z_inf_tilde(cfg_.alpha0);
  const GridMap map(cfg_.zmax_zinf);
  dxi_ = 1.0 / double(n_ - 1);
  x_.resize(n_);
  dx_dxi_.resize(n_);
  z0_.resize(n_);
  s_.resize(n_);
  q_.resize(n_);
  ds_.resize(n_);
  vol_.resize(n_);
  for (size_t i = 0; i < n_; ++i) {
    const double xi = dxi_ * double(i);
    x_[i] = map.x(xi);
    dx_dxi_[i] = map.dx_dxi(xi);
    z0_[i] = zinf * x_[i];
    s_[i] = std::tanh(x_[i]);
    const double c = std::cosh(x_[i]);
    q_[i] = 1.0 / (c * c);  // 1 - s^2 without cancellation
  }
  for (size_t i = 0; i + 1 < n_; ++i)
    ds_[i] = std::sinh(x_[i + 1] - x_[i]) / (std::cosh(x_[i]) * std::cosh(x_[i + 1]));
  const double xl = x_[n_ - 1];
  ds_[n_ - 1] = 2.0 * std::exp(-2.0 * xl) / (1.0 + std::exp(-2.0 * xl));  // 1 - tanh x
  vol_[0] = 0.5 * ds_[0];
  for (size_t i = 1; i < n_; ++i) vol_[i] = 0.5 * (ds_[i - 1] + ds_[i]);

  // Initial state: B^2 = alpha0 rho, rho = (1 - s^2)/(1 + alpha0), eqs. (20)-(21).
  phi_.resize(n_);
  B_.resize(n_);
  for (size_t i = 0; i < n_; ++i) {
    const double rho = q_[i] / zinf;
    B_[i] = std::sqrt(cfg_.alpha0 * rho);
    phi_[i] = B_[i] / rho;
  }
  phi_prev_ = phi_;
  dt_max_ = cfg_.dt_max;
  for (auto* v : {&rhs_, &K_, &dK_, &dBdphi_, &res_, &phi_new_, &B_new_, &lower_, &diag_, &upper_,
                  &work_})
    v->assign(n_, 0.0);
}

// B from Phi = B/rho and B^2 + rho = q (eq. 18): the positive root of Phi B^2 + B - Phi q = 0.
void FdSolver::compute_B(const std::vector<double>& phi, std::vector<double>& B) const {
  for (size_t i = 0; i < n_; ++i) {
    const double p = phi[i], q = q_[i];
    B[i] = 2.0 * p * q / (1.0 + std::sqrt(1.0 + 4.0 * p * p * q));
  }
}

// K = B^2 / (rho^{1/2} + eps rho^{-2}) and dK/dB along eq. (18) (drho/dB = -2B).
double FdSolver::coefficient(double B, size_t i, double* dK_dB) const {
  const double rho = q_[i] - B * B;
  if (rho <= 0.0) {
    *dK_dB = 0.0;
    return 0.0;
  }
  const double sr = std::sqrt(rho);
  const double D = layer::drift_denominator(rho, cfg_.eps);
  const double dD_drho = 0.5 / sr - 2.0 * cfg_.eps / (rho * rho * rho);
  const double K = B * B / D;
  *dK_dB = 2.0 * B / D + 2.0 * B * B * B * dD_drho / (D * D);
  return K;
}

void FdSolver::step(double dt_try) {
  const size_t n = n_;
  for (int attempt = 0; attempt <= kMaxHalvings; ++attempt, dt_try *= 0.5) {
    const double dt = dt_try;
    // Variable-step BDF2 coefficients (first step: implicit Euler).
    double c0 = 1.0, c1 = 1.0, c2 = 0.0;
    if (steps_ > 0) {
      const double w = dt / dt_prev_;
      c0 = (1.0 + 2.0 * w) / (1.0 + w);
      c1 = 1.0 + w;
      c2 = w * w / (1.0 + w);
    }
    for (size_t i = 0; i < n; ++i) {
      rhs_[i] = c1 * phi_[i] - c2 * phi_prev_[i];
      const double extrap = steps_ > 0 ? dt / dt_prev_ * (phi_[i] - phi_prev_[i]) : 0.0;
      phi_new_[i] = std::max(phi_[i] + extrap, 0.5 * phi_[i]);  // predictor
    }
    bool converged = false;
    for (int it = 0; it < kNewtonMaxIter && !converged; ++it) {
      ++newton_total_;
      compute_B(phi_new_, B_new_);
      for (size_t i = 0; i < n; ++i) {
        K_[i] = coefficient(B_new_[i], i, &dK_[i]);
        const double rho = q_[i] - B_new_[i] * B_new_[i];
        dBdphi_[i] = rho * rho / (rho + 2.0 * B_new_[i] * B_new_[i]);
      }
      // Residual R = c0 Phi - rhs - dt (F_i - F_{i-1}) / vol_i and its tridiagonal Jacobian.
      double F_left = 0.0, dFl_dBl = 0.0, dFl_dBr = 0.0;  // face i-1/2 (mid-plane: zero flux)
      for (size_t i = 0; i < n; ++i) {
        const double Br = (i + 1 < n) ? B_new_[i + 1] : 0.0;  // surface node: B = 0
        const double Kr = (i + 1 < n) ? K_[i + 1] : 0.0;
        const double dKr = (i + 1 < n) ? dK_[i + 1] : 0.0;
        const double Kf = 0.5 * (K_[i] + Kr);
        const double gB = (Br - B_new_[i]) / ds_[i];
        const double F_right = Kf * gB;
        const double dFr_dBi = 0.5 * dK_[i] * gB - Kf / ds_[i];
        const double dFr_dBr = 0.5 * dKr * gB + Kf / ds_[i];
        res_[i] = c0 * phi_new_[i] - rhs_[i] - dt * (F_right - F_left) / vol_[i];
        const double a = dt / vol_[i];
        // d R_i / d Phi_j = c0 delta_ij - a (dF_r/dB_j - dF_l/dB_j) dB_j/dPhi_j
        diag_[i] = c0 - a * (dFr_dBi - dFl_dBr) * dBdphi_[i];
        lower_[i] = i > 0 ? a * dFl_dBl * dBdphi_[i - 1] : 0.0;
        upper_[i] = i + 1 < n ? -a * dFr_dBr * dBdphi_[i + 1] : 0.0;
        F_left = F_right;
        dFl_dBl = dFr_dBi;
        dFl_dBr = dFr_dBr;
      }
      for (size_t i = 0; i < n; ++i) res_[i] = -res_[i];
      solve_tridiagonal(lower_, diag_, upper_, res_, work_);  // res_ <- Newton update
      double worst = 0.0;
      bool finite = true;
      for (size_t i = 0; i < n; ++i) {
        const double d = res_[i];
        if (!std::isfinite(d)) finite = false;
        worst = std::max(worst, std::abs(d) / std::max(phi_new_[i], 1e-300));
        phi_new_[i] = std::max(phi_new_[i] + d, 0.1 * phi_new_[i]);  // keep B, rho > 0
      }
      if (!finite) break;
      converged = worst < kNewtonTol || (it > 2 && worst < 1e3 * kNewtonTol);
    }
    if (!converged) continue;
    phi_prev_.swap(phi_);
    phi_.swap(phi_new_);
    compute_B(phi_, B_);
    t_ += dt;
    dt_prev_ = dt;
    ++steps_;
    return;
  }
  throw std::runtime_error("fd: Newton iteration failed to converge at t~ = " + std::to_string(t_) +
                           " even with a step of " + std::to_string(dt_try) +
                           "; try a larger fd_points or a smaller fd_dt_max");
}

void FdSolver::check_reachable(double t_target) const {
  StepSchedule::check_budget("fd", t_, t_target, steps_, dt_max_, "fd_dt_max");
}

void FdSolver::advance_to(double t_target) {
  check_reachable(t_target);
  while (!StepSchedule::reached(t_, t_target)) {
    step(StepSchedule::next(t_, t_target, steps_, dt_prev_, dt_max_));
    t_ = StepSchedule::snap(t_, t_target);
    report_progress(t_);
  }
}

double FdSolver::flux() const {
  double m = 0.0;
  for (size_t i = 0; i < n_; ++i) m += phi_[i] * vol_[i];
  return m;
}

double FdSolver::surface_flux() const {
  double dK;
  const size_t l = n_ - 1;
  const double K = coefficient(B_[l], l, &dK);
  return 0.5 * K * (0.0 - B_[l]) / ds_[l];
}

Profile FdSolver::profile() const {
  Profile p;
  p.t_tilde = t_;
  const size_t n = n_;
  p.z.resize(n);
  p.sigma = s_;
  p.rho.resize(n);
  p.B = B_;
  p.vd.assign(n, 0.0);
  p.v.assign(n, 0.0);
  const double h = dxi_;
  for (size_t i = 0; i < n; ++i) p.rho[i] = phi_[i] > 0.0 ? B_[i] / phi_[i] : q_[i];
  // z(s) from dz/dx = q / rho (ds/dx = q for s = tanh x), trapezoidal rule in x, eq. (17);
  // exact for the initial state, where q / rho = 1 + alpha0.
  p.z[0] = 0.0;
  for (size_t i = 1; i < n; ++i)
    p.z[i] = p.z[i - 1] + 0.5 * (x_[i] - x_[i - 1]) * (q_[i - 1] / p.rho[i - 1] + q_[i] / p.rho[i]);
  // v_d = -(1/D) dB^2/ds, eq. (19), with dB^2/ds = (dB^2/dxi) / (q x'), second order in xi.
  std::vector<double> b2(n);
  for (size_t i = 0; i < n; ++i) b2[i] = B_[i] * B_[i];
  for (size_t i = 1; i < n; ++i) {
    const double d = (i + 1 < n) ? (b2[i + 1] - b2[i - 1]) / (2.0 * h)
                                 : (3.0 * b2[i] - 4.0 * b2[i - 1] + b2[i - 2]) / (2.0 * h);
    p.vd[i] = -d / (q_[i] * dx_dxi_[i]) / layer::drift_denominator(p.rho[i], cfg_.eps);
  }
  // Quasi-static contraction speed v = dz/dt at fixed s = int_0^s d(1/rho)/dt ds,
  // with d(1/rho)/dt = 2 B (dB/dPhi) (dPhi/dt) / rho^2 and dPhi/dt from eq. (16).
  std::vector<double> rate(n);
  double F_left = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double dK;
    const double Ki = coefficient(B_[i], i, &dK);
    double Kr = 0.0, Br = 0.0;
    if (i + 1 < n) Br = B_[i + 1], Kr = coefficient(Br, i + 1, &dK);
    const double F_right = 0.5 * (Ki + Kr) * (Br - B_[i]) / ds_[i];
    const double dphi_dt = (F_right - F_left) / vol_[i];
    F_left = F_right;
    const double rho = p.rho[i], B = B_[i];
    rate[i] = 2.0 * B * (rho * rho / (rho + 2.0 * B * B)) * dphi_dt / (rho * rho) * q_[i] *
              dx_dxi_[i];
  }
  for (size_t i = 1; i < n; ++i) p.v[i] = p.v[i - 1] + 0.5 * h * (rate[i - 1] + rate[i]);
  return p;
}

Diagnostics FdSolver::diagnostics() const {
  Diagnostics d;
  d.steps = steps_;
  d.dt = dt_prev_;
  d.limiter = dt_prev_ >= dt_max_ ? "fd_dt_max" : "growth from the first step";
  const Profile p = profile();
  double z_half = 0.0;
  const double half = 0.5 * p.rho[0];
  for (size_t i = 1; i < p.size(); ++i)
    if (p.rho[i] <= half) {
      const double f = (p.rho[i - 1] - half) / (p.rho[i - 1] - p.rho[i]);
      z_half = p.z[i - 1] + f * (p.z[i] - p.z[i - 1]);
      break;
    }
  d.values = {{"B_c", p.B[0]},
              {"rho_c", p.rho[0]},
              {"flux", flux()},
              {"z_half", z_half},
              {"surface_flux", surface_flux()},
              {"newton_iterations", double(newton_total_)}};
  return d;
}

SolverState FdSolver::snapshot() const {
  SolverState st;
  st.solver = name();
  st.units = "tilde units (paper eq. 15): phi = B~/rho~ at the grid nodes";
  st.arrays = {{"phi", phi_}, {"phi_prev", phi_prev_}};
  st.scalars = {{"t_tilde", t_},          {"dt_prev", dt_prev_},       {"steps", double(steps_)},
                {"newton_total", double(newton_total_)}, {"points", double(n_)},
                {"alpha0", cfg_.alpha0}, {"zmax_zinf", cfg_.zmax_zinf}, {"eps", cfg_.eps},
                {"dt_max", cfg_.dt_max}};
  return st;
}

void FdSolver::restore(const SolverState& st) {
  if (st.solver != name())
    throw std::runtime_error("snapshot is of solver '" + st.solver + "', not 'fd'");
  const auto& phi = st.array("phi");
  const auto& phi_prev = st.array("phi_prev");
  if (phi.size() != n_ || phi_prev.size() != n_ || st.scalar("points") != double(n_))
    throw std::runtime_error("fd snapshot has " + std::to_string(phi.size()) +
                             " points but the solver has " + std::to_string(n_) +
                             " (set fd_points to match)");
  if (st.scalar("alpha0") != cfg_.alpha0 || st.scalar("zmax_zinf") != cfg_.zmax_zinf)
    throw std::runtime_error("fd snapshot was made with another alpha0 or fd_zmax grid");
  for (double v : phi)
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::runtime_error("fd snapshot holds an invalid flux-to-mass ratio (corrupt file?)");
  st.finite_array("phi_prev", n_);
  // every scalar checked before anything is changed
  const double t = st.real("t_tilde", 0.0, kMaxRestoredTime);
  const double dt_prev = st.real("dt_prev", 0.0, kMaxRestoredTime);
  const long steps = st.integer("steps", 0, kMaxRestoredCount);
  const long newton_total = st.integer("newton_total", 0, kMaxRestoredCount);
  const double eps = st.real("eps", 0.0, kMaxRestoredReal);
  const double dt_max = st.real("dt_max", 0.0, kMaxRestoredTime);
  phi_ = phi;
  phi_prev_ = phi_prev;
  t_ = t;
  dt_prev_ = dt_prev;
  steps_ = steps;
  newton_total_ = newton_total;
  cfg_.eps = eps;
  cfg_.dt_max = dt_max_ = dt_max;
  compute_B(phi_, B_);
}

void FdSolver::update_parameters(const Params& p, const std::vector<std::string>& names) {
  for (const auto& name : names) {
    if (name == "ion_c_prime") {
      cfg_.eps = p.tilde_units().eps_tilde;
    } else if (name == "fd_dt_max") {
      cfg_.dt_max = dt_max_ = p.real("fd_dt_max");
    } else if (find_param(name)->group != "thermal") {  // thermal: FdThermalSolver's
      throw_not_mid_run(name, this->name());
    }
  }
}

}  // namespace adl
