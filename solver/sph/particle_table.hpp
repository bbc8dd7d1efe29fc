#pragma once
// The SPH's particles as tables in tilde units: what output (solver/io/particles_io) and
// drawing read, without the solver.
#include <string>
#include <utility>
#include <vector>

namespace adl::sph {

// One species' particles in tilde units, for output and drawing.
struct ParticleTable {
  std::vector<double> z, rho, B, vd, v, mass, h;  // z~, rho~ (neutral), B~, v_d~, v~, sigma~, z~
  std::vector<double> rho_i;                      // ion density, kg/m^3
  std::vector<int> flag;                          // 0 cloud, 1 boundary, 2 bared, 3 envelope
  std::vector<long> id;
  // energy equation on: per-particle thermal fields (T_K, u, rates by term in W/m^3, Field's
  // criterion), as the profile's extra columns
  std::vector<std::pair<std::string, std::vector<double>>> extra;
};

}  // namespace adl::sph
