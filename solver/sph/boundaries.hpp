#pragma once
// Boundary regions and bared ions (paper section 3).
// The cloud spans -4.5 z_inf .. +4.5 z_inf; beyond each edge a boundary region of 4 h holds
// boundary particles of both species. They take part in every neighbour sum (so the inner
// particles near the edge have full neighbour sets) but their drift velocity, drag and
// pressure accelerations are extrapolated linearly from the two outermost cloud particles on
// their side. Ions that drift out of the neutrals ("bared": no neutral inside their
// cross-species support) join the boundary treatment at the next step; each such event is
// counted and recorded.
// boundaries.cpp holds SphSolver's boundary ions as well (rebuild_boundary_ions,
// boundary_rule, extrapolate_boundary_field).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace adl::sph {

// f at every non-cloud particle := linear extrapolation in z from the two outermost cloud
// particles on the same side (z sorted). Needs at least two cloud particles on each side that
// has non-cloud particles; returns false otherwise.
// order 0: the value of the outermost cloud particle (constant extrapolation).
bool extrapolate_from_cloud(const std::vector<double>& z, const std::vector<std::uint8_t>& flag,
                            std::vector<double>& f, int order = 1);

// Classifies the ions before the neighbour sums (z sorted, boundary ions skipped):
//  - bared: no neutral at all within 2 h_cross -> flag Bared (its index is returned);
//  - envelope: a cloud ion beyond the outermost cloud neutral on its side -> flag Envelope
//    (it keeps its flux and is frozen into the boundary neutrals; counted in `envelope`);
//    with escape_beyond_edge it leaves the layer instead, flagged Bared and returned with them.
struct EdgeEvents {
  std::vector<size_t> bared;
  long envelope = 0;
};
EdgeEvents classify_edge_ions(const std::vector<double>& z_ions,
                              const std::vector<double>& h_cross,
                              const std::vector<double>& z_neutrals,
                              const std::vector<std::uint8_t>& neutral_flag,
                              bool escape_beyond_edge, std::vector<std::uint8_t>& ion_flag);

}  // namespace adl::sph
