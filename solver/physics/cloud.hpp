#pragma once
// The cloud: the layer out to the cloud edge, sph_cloud_edge z_inf (paper: 4.5 z_inf, the
// extent of its Fig. 1), with the out-of-cloud medium beyond. One statement of where the
// edge is, for the solvers' in-cloud diagnostics and the frames' shading.
#include "solver/core/params.hpp"
#include "solver/physics/layer.hpp"

namespace adl::layer {

// The cloud edge in initial z / z_inf (the parameter sph_cloud_edge).
inline double cloud_edge_zinf(const Params& p) { return p.real("sph_cloud_edge"); }
// The cloud edge in tilde units.
inline double cloud_edge_tilde(const Params& p) {
  return cloud_edge_zinf(p) * z_inf_tilde(p.real("alpha0"));
}

}  // namespace adl::layer
