#pragma once
// Condensations of the fragmenting 2D layer: where its column density along x rises above
// a threshold times the mean, each contiguous stretch (periodic in x) is one condensation,
// with its mass, the flux its ions carry, the mass-to-flux ratio against the layer's
// initial one, and its peak density (docs/fragmentation.md).
#include <vector>

namespace adl::sph2d {

class Sph2dSolver;

struct Condensation {
  double x = 0;             // column-weighted centre, z~, in [0, L_x)
  double width = 0;         // extent along x above the threshold, z~
  double mass = 0;          // neutral mass (per unit length in y, layer units)
  double flux = 0;          // flux its ions carry (layer units)
  double mass_to_flux = 0;  // (mass / flux) / (the layer's initial M / Phi); inf: no field
  double peak_rho = 0;      // largest neutral density among its particles, rho~
  double contrast = 0;      // its largest column / the mean column
};

struct CondensationReport {
  std::vector<Condensation> condensations;
  double mean_spacing = 0;  // mean distance between neighbouring centres, z~ (0: fewer than 2)
  double max_contrast = 0;  // the largest column over the mean
  int bins = 0;             // columns along x
};

// Columns of width about z_inf / 2 (at least 16 in the box); a condensation is a stretch
// above `threshold` times the mean column (> 1).
CondensationReport find_condensations(const Sph2dSolver& s, double threshold = 1.5);

}  // namespace adl::sph2d
