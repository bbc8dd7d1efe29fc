#pragma once
// A map of the 2D layer's neutral density: log10 rho~ summed exactly over the particles'
// kernels at every pixel centre (as splash does), periodic in x, in a colour map with a colour
// bar strip at the right (docs/layer2d.md).
#include "render/context.hpp"

namespace adl::sph2d {
class Sph2dSolver;
}

namespace adl::app {

struct Layer2dMapRange {
  double log_rho_min = -3.0, log_rho_max = 0.5;  // colour bar limits, log10 rho~
};

// The kernel sum on an nx x nz grid of pixel centres over x in [0, L_x), z in [-Z, Z]
// (row 0 at z = +Z); Z from the outermost neutral.
std::vector<double> layer2d_density_grid(const sph2d::Sph2dSolver& s, int nx, int nz, double* z_half);

render::Image layer2d_density_map(const sph2d::Sph2dSolver& s, int width, int height,
                                  const Layer2dMapRange& range = {});

}  // namespace adl::app
