#pragma once
// Output of the SPH particles of one species (adlayer sph): a CSV per output time (a
// comment line "# t_tilde=<t~> t_yr=<years> step=<n>", a header, a row per particle) and
// an HDF5 group with a dataset per column (unit, si_unit, to_si and description attributes).
#include <string>

#include "solver/core/units.hpp"

namespace adl {
namespace sph {
struct ParticleTable;
}

namespace io {

class H5Writer;

// Throws std::runtime_error naming the path if it cannot be written.
void write_particles_csv(const std::string& path, const sph::ParticleTable& t, double t_tilde,
                         double t_yr, long step);
// The group's datasets carry unit, si_unit, to_si (from `u`) and description; flag is an
// integer code with flag_values/flag_meanings, id a 64-bit integer.
void write_particles_h5(H5Writer& h5, const std::string& group, const sph::ParticleTable& t,
                        const TildeUnits& u);

}  // namespace io
}  // namespace adl
