#pragma once
// Profiles of a run in one HDF5 file: /profiles/t_0000, t_0001, ... (attributes t_tilde,
// t_yr, time_label) with {z,sigma,rho,B,vd,v}_tilde and the energy equation's fields, each
// with unit, si_unit, to_si (multiply to get SI) and description attributes; /summary/<column>
// datasets likewise; provenance (kind "profiles") and parameters. docs/file-format.md.
#include <string>
#include <vector>

#include "solver/io/csv.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl::io {

void write_profiles_h5(const std::string& path, const std::string& solver,
                       const std::vector<Profile>& profiles, const Table& summary,
                       const Params& params, const std::string& command_line);

}  // namespace adl::io
