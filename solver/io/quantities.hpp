#pragma once
// What a number in an adlayer file means: its unit as stored, the SI unit, the factor to SI
// (value_SI = value * to_si) and a description. One table for every file (profiles, particles,
// summaries, snapshot states) so that each dataset carries the same four attributes
// (docs/file-format.md). A quantity not in the table is described honestly: unit as given,
// si_unit "unknown", to_si NaN.
#include <string>
#include <vector>

#include "solver/core/units.hpp"

namespace adl::io {

struct Quantity {
  std::string unit;         // as stored, e.g. "1 (tilde units, eq. 15)"
  std::string si_unit;      // e.g. "T"; "1" for pure numbers and counts
  double to_si = 1.0;       // value_SI = value * to_si
  std::string description;  // one sentence
};

// A pure number or a count (unit "1", si_unit "1", to_si 1).
Quantity number(const std::string& description);

// The profile fields (z_tilde, sigma_tilde, rho_tilde, B_tilde, vd_tilde, v_tilde).
Quantity profile_quantity(const std::string& name, const TildeUnits& u);
// The SPH particle columns (z_tilde, rho_tilde, B_tilde, vd_tilde, v_tilde, mass, h, rho_i).
Quantity particle_quantity(const std::string& name, const TildeUnits& u);
// An energy-equation column, its unit the name's suffix (T_K, Lambda_line_W_m3, u_J_kg,
// growth_time_yr, criterion, unstable).
Quantity thermal_quantity(const std::string& name);
// A summary column of fd, grid or sph (t_tilde, t_yr, B_c, flux, steps, wall_s, ...).
// `sound_speed` (m/s) gives the grid's energies their SI factor.
Quantity summary_quantity(const std::string& name, const TildeUnits& u, double sound_speed);
// A state array of a snapshot of `solver` ("fd", "grid", "sph"); `units` is the state's own
// unit string (SolverState::units), used for arrays the table does not know.
Quantity state_quantity(const std::string& solver, const std::string& array,
                        const std::string& units, const TildeUnits& u);

// The SPH particle flags: code k means kFlagMeanings[k] (solver/sph/particles.hpp).
extern const std::vector<std::string> kFlagMeanings;  // cloud boundary bared envelope

}  // namespace adl::io
