#include "solver/sph/sph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "solver/sph/density.hpp"
#include "solver/sph/ion_stepper.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/sph/sph_common.hpp"

namespace adl::sph {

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
  const std::string cause = stepper_->oscillation_cause(cfg_, place, edge);
  return "sph: unstable step at t~ = " + fmt(time()) + " (step " + std::to_string(steps_) +
         "): the field of ion " + std::to_string(id) + " has overshot back and forth " +
         std::to_string(oscillation_.steps()) + " steps in a row, growing x" +
         fmt(oscillation_.growth()) + " (last change " + fmt(oscillation_.relative_change()) +
         " of B); " + cause;
}

// The collapsing-step stop: the step against the first, and why: an explicit drift beyond
// its limit, a collapsing layer, or else the fastest ion (the particle that sets the step).
std::string SphSolver::collapse_message(double dt_now, const std::string& name) const {
  const double rho_c = central_density() * cfg_.code.density / cfg_.tilde.density;
  const double max_ratio = stepper_->max_diffusion_ratio();
  std::string cause;
  if (max_ratio > 1.0) {
    cause = "; the drift was stepped at up to " + fmt(max_ratio) +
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
  return "sph: the time step fell to " + fmt(dt_now * to_tilde_time_) + " t~, " +
         fmt(dt_now / dt_first_) + " of the first step (sph_min_dt_ratio = " +
         fmt(cfg_.min_dt_ratio) + "), limited by " + name + ", at t~ = " + fmt(time()) +
         " after " + std::to_string(steps_) + " steps; central density " + fmt(rho_c_first_) +
         " -> " + fmt(rho_c) + " (tilde)" + cause;
}

long SphSolver::drift_stages() const { return stepper_->stages(); }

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
  energy_->add_profile_fields(*this, p);  // energy equation: the thermal fields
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
      {"reflected", double(reflected_)},
      {"com_z", centre_of_mass() * c.length / u.length},
      {"rho_c", central_density() * c.density / u.density},
      {"B_c", central_field() * c.B / u.B},
      {"dt_velocity", cfg_.courant * terms_.velocity * to_tilde_time_},
      {"dt_alfven_ion", cfg_.courant * terms_.alfven_ion * to_tilde_time_},
      {"dt_sound", cfg_.courant * terms_.sound * to_tilde_time_},
      {"dt_magnetosonic", cfg_.courant * terms_.magnetosonic * to_tilde_time_},
      {"dt_diffusion", cfg_.courant * terms_.diffusion * to_tilde_time_},
      {"rkl2_stages", double(drift_stages())},  // rkl2 mode: drift stages over all steps
      {"rejected_steps", double(rejected_steps_)},  // rkl2 steps retried with half the step
  };
  energy_->add_diagnostics(*this, d);  // energy equation: temperatures, energies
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
  std::vector<double> B;
  interpolate_from_nearest(n_.z, i_.z, i_.B, cfg_.neville_points, B);
  ParticleTable t =
      table_in_tilde_units({n_.z, n_.rho, B, n_.vd, n_.v, n_.mass, n_.h, n_.rho_i, n_.flag, n_.id});
  energy_->add_table_fields(*this, t);  // energy equation: T, u, the thermal fields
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


double SphSolver::temperature_of(double u) const {
  return u * cfg_.code.velocity * cfg_.code.velocity / cfg_.thermal.specific_heat_v();
}

LayerEnergy SphSolver::layer_energy(bool cloud_only) const {
  LayerEnergy e;
  for (size_t k = 0; k < n_.size(); ++k) {
    if (cloud_only && !is_cloud(n_.flag[k])) continue;
    e.kinetic += 0.5 * n_.mass[k] * n_.v[k] * n_.v[k];
    e.thermal += n_.mass[k] * energy_->specific_energy(n_, k, cfg_);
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

}  // namespace adl::sph
