#pragma once
// Profiles of a run in one HDF5 file: /profiles/t_<T>/{z,sigma,rho,B,vd,v}_tilde,
// each with unit, description, si_unit and to_si (multiply to get SI) attributes;
// /summary/<column> datasets; provenance and parameters (see hdf5_file.hpp).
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
