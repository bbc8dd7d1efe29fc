#include "solver/sph/boundaries.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/sph/particles.hpp"
#include "solver/sph/sph_common.hpp"
#include "solver/sph/sph_solver.hpp"

namespace adl::sph {

bool extrapolate_from_cloud(const std::vector<double>& z, const std::vector<std::uint8_t>& flag,
                            std::vector<double>& f, int order) {
  const size_t n = z.size();
  // the two outermost cloud particles on each side
  size_t lo[2] = {n, n}, hi[2] = {n, n};
  for (size_t k = 0, found = 0; k < n && found < 2; ++k)
    if (is_cloud(flag[k])) lo[found++] = k;
  for (size_t k = n, found = 0; k-- > 0 && found < 2;)
    if (is_cloud(flag[k])) hi[found++] = k;
  bool ok = true;
  for (size_t k = 0; k < n; ++k) {
    if (is_cloud(flag[k])) continue;
    const size_t* pair = z[k] < 0.0 ? lo : hi;  // [outermost, next inward]
    if (pair[0] == n || pair[1] == n || z[pair[0]] == z[pair[1]]) {
      ok = false;
      continue;
    }
    const double slope =
        order == 0 ? 0.0 : (f[pair[0]] - f[pair[1]]) / (z[pair[0]] - z[pair[1]]);
    f[k] = f[pair[0]] + slope * (z[k] - z[pair[0]]);
  }
  return ok;
}

EdgeEvents classify_edge_ions(const std::vector<double>& z_ions,
                              const std::vector<double>& h_cross,
                              const std::vector<double>& z_neutrals,
                              const std::vector<std::uint8_t>& neutral_flag,
                              bool escape_beyond_edge, std::vector<std::uint8_t>& ion_flag) {
  EdgeEvents ev;
  double z_lo = 0.0, z_hi = 0.0;  // outermost cloud neutrals
  for (size_t k = 0; k < z_neutrals.size(); ++k)
    if (is_cloud(neutral_flag[k])) {
      z_lo = z_neutrals[k];
      break;
    }
  for (size_t k = z_neutrals.size(); k-- > 0;)
    if (is_cloud(neutral_flag[k])) {
      z_hi = z_neutrals[k];
      break;
    }
  SortedWalker walk(z_neutrals);
  for (size_t a = 0; a < z_ions.size(); ++a) {
    if (ion_flag[a] == std::uint8_t(Flag::Boundary) || ion_flag[a] == std::uint8_t(Flag::Bared))
      continue;
    const auto [lo, hi] = walk.range_within(z_ions[a], kKernelSupport * h_cross[a]);
    const bool beyond = z_ions[a] < z_lo || z_ions[a] > z_hi;
    if (lo == hi || (escape_beyond_edge && beyond)) {
      ion_flag[a] = std::uint8_t(Flag::Bared);
      ev.bared.push_back(a);
    } else if (is_cloud(ion_flag[a]) && beyond) {
      ion_flag[a] = std::uint8_t(Flag::Envelope);
      ++ev.envelope;
    }
  }
  return ev;
}

// ---- the solver's boundary ions (SphSolver) ----------------------------------------------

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

}  // namespace adl::sph
