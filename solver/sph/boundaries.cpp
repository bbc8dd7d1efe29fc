#include "solver/sph/boundaries.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "solver/core/units.hpp"
#include "solver/sph/forces.hpp"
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
  if (cfg_.closed()) {
    rebuild_mirror_ions();
    return;
  }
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
  if (cfg_.closed()) {  // the mirror image of cloud ion `edge` (the surface held)
    r.edge = k < lo ? lo + (lo - k) - 1 : hi - (k - hi) + 1;
    r.position = {{long(r.edge), long(r.edge)}, {-1.0, 0.0}};
    r.field_scale = 1.0;
    return r;
  }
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

// ---- the closed edge (sph_boundary_field = closed) ---------------------------------------
// The cloud is closed: its outermost neutral layer is a free surface held by the envelope
// outside, and no ion crosses it (v_d = 0 there, so no flux leaves). Continuum statement
// (docs/sph.md, docs/grid.md): at the surface sigma_s, dB/dz = 0 (eq. 19: no drift) and the
// total pressure p + B^2/2mu0 = 2 pi G (sigma_inf^2 - sigma_s^2), the weight of the envelope
// above (eq. 25 integrated); the field beyond is the cloud's edge field B_s, so the
// envelope's gas supplies the rest.

// The boundary neutrals (per side, j = 1 .. depth outward) carry the outermost cloud
// neutral's mass m_e and sit at z_edge +- j m_e/rho_e, its own volume of the last evaluation
// (the density continued flat), with the edge's velocity gradient continued (v_k = v_e +
// (z_k - z_e) dv/dz from the two outermost): as the edge expands (the flux piles up there)
// the boundary region expands with it and carries the edge ions along. The surface lies
// half that volume beyond the edge neutral.
void SphSolver::place_boundary_neutrals() {
  const size_t n = n_.size(), depth = boundary_ions_per_side_;
  // the two outermost cloud neutrals on each side: [side][0] outermost, [side][1] next
  size_t edge[2][2] = {{n, n}, {n, n}};
  const auto outer = [&](size_t k, size_t than, int side) {
    return than == n || (side == 0 ? n_.z[k] < n_.z[than] : n_.z[k] > n_.z[than]);
  };
  for (size_t k = 0; k < n; ++k) {
    if (!is_cloud(n_.flag[k])) continue;
    for (int side = 0; side < 2; ++side) {
      if (outer(k, edge[side][0], side)) {
        edge[side][1] = edge[side][0];
        edge[side][0] = k;
      } else if (outer(k, edge[side][1], side)) {
        edge[side][1] = k;
      }
    }
  }
  double volume[2], stretch[2], stretch_half[2];
  for (int side = 0; side < 2; ++side) {
    const size_t e = edge[side][0], f = edge[side][1];
    volume[side] = (side == 0 ? -1.0 : 1.0) * n_.mass[e] / n_.rho[e];
    z_surface_[side] = n_.z[e] + 0.5 * volume[side];
    // the edge's velocity gradient, continued outward (the envelope stretches with it)
    const double dz = n_.z[e] - n_.z[f];
    stretch[side] = (n_.v[e] - n_.v[f]) / dz;
    stretch_half[side] = (n_.v_half[e] - n_.v_half[f]) / dz;
  }
  for (size_t k = 0; k < n; ++k) {
    if (is_cloud(n_.flag[k])) continue;
    // set_up's ids: depth boundary neutrals below the cloud (id depth - j), depth above
    const long id = n_.id[k];
    const int side = id >= long(depth) ? 1 : 0;
    const size_t e = edge[side][0];
    const double j = side ? double(id - long(n - depth - 1)) : double(long(depth) - id);
    const double offset = j * volume[side];
    n_.z[k] = n_.z[e] + offset;
    n_.mass[k] = n_.mass[e];
    n_.v[k] = n_.v[e] + stretch[side] * offset;
    n_.v_half[k] = n_.v_half[e] + stretch_half[side] * offset;
  }
}

// Cloud ions beyond a surface (a step's overshoot; their mirror images hold them back
// otherwise) are reflected into the cloud with their flux, then the ions re-sorted.
void SphSolver::confine_ions() {
  bool moved = false;
  for (size_t k = 0; k < i_.size(); ++k) {
    if (!is_cloud(i_.flag[k])) continue;
    for (int side = 0; side < 2; ++side) {
      const double zs = z_surface_[side];
      if (side == 0 ? i_.z[k] < zs : i_.z[k] > zs) {
        i_.z[k] = 2.0 * zs - i_.z[k];
        ++reflected_;
        moved = true;
      }
    }
  }
  if (moved && sorting_permutation(i_.z, perm_)) i_.permute(perm_, scratch_);
}

// The boundary ions are the mirror images of the outermost cloud ions about the surface:
// z_k = 2 z_s - z_m, h_k = h_m, B_k = B_m (extrapolate_boundary_field), v_d,k = -v_d,m
// (mirror_boundary_drift), so dB/dz = 0 and v_d = 0 at the surface.
void SphSolver::rebuild_mirror_ions() {
  std::vector<char>& keep = keep_;
  keep.assign(i_.size(), 0);
  for (size_t k = 0; k < i_.size(); ++k) keep[k] = is_cloud(i_.flag[k]);
  i_.keep_only(keep);
  const size_t nb = boundary_ions_per_side_;
  if (i_.size() < 2 * nb)
    throw std::runtime_error("sph: fewer than " + std::to_string(2 * nb) +
                             " cloud ions for the closed edge's mirror images");
  i_.padded(nb, nb, padded_);
  std::swap(i_, padded_);
  const size_t lo = nb, hi = i_.size() - nb - 1;
  for (size_t j = 1; j <= nb; ++j) {
    for (size_t k : {lo - j, hi + j}) {
      const size_t m = boundary_rule(k).edge;
      i_.z[k] = 2.0 * z_surface_[k < lo ? 0 : 1] - i_.z[m];
      i_.h[k] = i_.h[m];
    }
  }
}

void SphSolver::mirror_boundary_drift() {
  for (size_t k = 0; k < i_.size(); ++k)
    if (i_.flag[k] == std::uint8_t(Flag::Boundary)) i_.vd[k] = -i_.vd[boundary_rule(k).edge];
}

// The boundary neutrals' pressure: the gas pressure just outside the surface, the
// envelope's weight above it, 2 pi G (sigma_inf^2 - sigma_s^2) (sigma_s the cloud's column on
// that side), less the magnetic pressure B_s^2 / 2mu0 of the field beyond the surface (that
// of the outermost cloud ion on its side). Where B_s^2 / 2mu0 exceeds the weight the
// difference is negative and pulls the surface out: the cloud's own field then pushes the
// envelope (clamped at zero, the flux piling up at the edge would be held in). Corrects the
// cloud neutrals' pressure accelerations from the isothermal a^2 rho of the boundary neutrals
// to it.
void SphSolver::closed_boundary_pressure() {
  std::vector<std::uint8_t>& boundary = boundary_neutrals_;
  boundary.assign(n_.size(), 0);
  scratch_.assign(n_.size(), 0.0);
  const size_t nb = boundary_ions_per_side_;
  size_t outermost[2] = {n_.size(), 0};  // the outermost cloud neutrals (sorted)
  for (size_t k = 0; k < n_.size(); ++k)
    if (is_cloud(n_.flag[k])) outermost[0] = std::min(outermost[0], k), outermost[1] = k;
  double p_out[2];
  for (int side = 0; side < 2; ++side) {
    const size_t e = outermost[side];
    const double sigma_s = n_.sigma[e] + 0.5 * n_.mass[e];  // the cloud's column on that side
    const double b = i_.B[side == 0 ? nb : i_.size() - nb - 1];
    p_out[side] = 2.0 * si::pi * kG * (cfg_.sigma_inf * cfg_.sigma_inf - sigma_s * sigma_s) -
                  b * b / (2.0 * kMu0);
  }
  for (size_t k = 0; k < n_.size(); ++k) {
    if (is_cloud(n_.flag[k])) continue;
    boundary[k] = 1;
    scratch_[k] = p_out[n_.z[k] < 0.0 ? 0 : 1] / (n_.rho[k] * n_.rho[k]);
  }
  correct_pressure_of(boundary, n_.z, n_.mass, n_.h, n_.rho, cfg_.sound_speed, scratch_,
                      n_.acc_pressure);
}

}  // namespace adl::sph
