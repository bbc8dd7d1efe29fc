// What the 2D layer reports: the x-averaged profile (tilde units), conserved quantities,
// mode amplitudes.
#include <algorithm>
#include <cmath>
#include <complex>

#include "solver/physics/layer.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::sph2d {

double Sph2dSolver::neutral_mass() const {
  double m = 0;
  for (double v : n_.m) m += v;
  return m;
}
double Sph2dSolver::flux_carried() const {
  double f = 0;
  for (double v : i_.flux) f += v;
  return f;
}
double Sph2dSolver::momentum_x() const {
  double p = 0;
  for (size_t a = 0; a < n_.size(); ++a) p += n_.m[a] * n_.vx[a];
  return p;
}
double Sph2dSolver::momentum_z() const {
  double p = 0;
  for (size_t a = 0; a < n_.size(); ++a) p += n_.m[a] * n_.vz[a];
  return p;
}

double Sph2dSolver::max_speed() const {
  double v = 0;
  for (size_t a = 0; a < n_.size(); ++a) v = std::max(v, std::hypot(n_.vx[a], n_.vz[a]));
  return v;
}

double Sph2dSolver::mode_amplitude(int n, Parity parity) const {
  const double k = 2.0 * si::pi * n / cfg_.lx;
  std::complex<double> sum = 0.0;
  double mass = 0.0;
  for (size_t a = 0; a < n_.size(); ++a) {
    const double w = parity == Parity::Even ? n_.m[a] : n_.m[a] * n_.z[a] / cfg_.z_inf;
    sum += w * std::polar(1.0, -k * n_.x[a]);
    mass += n_.m[a];
  }
  return 2.0 * std::abs(sum) / mass;
}

double Sph2dSolver::column_variance(int n_bins) const {
  std::vector<double> col(size_t(n_bins), 0.0);
  for (size_t a = 0; a < n_.size(); ++a)
    col[std::min(size_t(n_bins) - 1, size_t(n_.x[a] / cfg_.lx * n_bins))] += n_.m[a];
  double mean = 0, var = 0;
  for (double c : col) mean += c / n_bins;
  for (double c : col) var += (c - mean) * (c - mean) / n_bins;
  return var / (mean * mean);
}

// Bins in |z| of two mid-plane spacings (both halves folded): the means of the particles'
// SPH density, field, outward drift and velocity in each bin that holds particles.
Profile Sph2dSolver::profile() const {
  Profile p;
  p.t_tilde = time();
  double z_max = 0;
  for (double z : n_.z) z_max = std::max(z_max, std::abs(z));
  const double width = 2.0 * std::sqrt(n_.m[0] / layer::initial_rho(0.0, cfg_.alpha0));
  const size_t bins = std::max<size_t>(1, size_t(std::ceil(z_max / width)) + 1);
  struct Bin {
    double count = 0, z = 0, rho = 0, v = 0, mass = 0, ions = 0, B = 0, vd = 0;
  };
  std::vector<Bin> bin(bins);
  auto bin_of = [&](double z) { return std::min(bins - 1, size_t(std::abs(z) / width)); };
  auto outward = [](double z, double v) { return z < 0 ? -v : v; };
  for (size_t a = 0; a < n_.size(); ++a) {
    Bin& b = bin[bin_of(n_.z[a])];
    b.count += 1;
    b.z += std::abs(n_.z[a]);
    b.rho += n_.rho[a];
    b.v += outward(n_.z[a], n_.vz[a]);
    b.mass += n_.m[a];
  }
  for (size_t a = 0; a < i_.size(); ++a) {
    Bin& b = bin[bin_of(i_.z[a])];
    b.ions += 1;
    b.B += i_.B[a];
    b.vd += outward(i_.z[a], i_.vdz[a]);
  }
  double sigma = 0.0;
  for (const Bin& b : bin) {
    if (b.count == 0) continue;
    p.z.push_back(b.z / b.count);
    p.sigma.push_back(sigma + 0.5 * b.mass / (2.0 * cfg_.lx));
    sigma += b.mass / (2.0 * cfg_.lx);
    p.rho.push_back(b.rho / b.count);
    p.B.push_back(b.ions > 0 ? b.B / b.ions : 0.0);
    // v_d in the 1D profiles' unit (half a z~ per t~): 2 / tau of layer units
    p.vd.push_back(b.ions > 0 ? 2.0 / cfg_.tau * b.vd / b.ions : 0.0);
    p.v.push_back(b.v / b.count / cfg_.tau);
  }
  return p;
}

Diagnostics Sph2dSolver::diagnostics() const {
  Diagnostics d;
  d.steps = steps_;
  d.dt = dt_last_ * cfg_.tau;
  d.limiter = limiter_;
  const double flux = flux_carried();
  d.values = {{"neutrals", double(n_.size())},
              {"ions", double(i_.size())},
              {"mass", neutral_mass()},
              {"flux_carried", flux},
              {"flux_escaped", flux_escaped_},
              {"flux_error", flux_initial_ > 0
                                 ? (flux + flux_escaped_ - flux_initial_) / flux_initial_
                                 : 0.0},
              {"ions_escaped", double(ions_escaped_)},
              {"momentum_x", momentum_x()},
              {"momentum_z", momentum_z()},
              {"mode_amplitude", mode_amplitude(cfg_.mode, cfg_.parity)},
              {"column_variance", column_variance(64)},
              {"v_max", max_speed() / cfg_.tau}};
  return d;
}

}  // namespace adl::sph2d
