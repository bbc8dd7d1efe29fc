#pragma once
// The 2D layer's particles for splash (Debian `splash`, docs/maps2d.md): one CSV per species
// in the columns splash recognises (x, y = z~, h, m, rho; tilde units), the neutrals with
// their mass and density, the ions with their flux as "m" and B~ as "rho" (so splash's
// rendering of rho draws B~ as adlayer's map does). splash's interpolation is not periodic:
// the particles whose kernels cross x = 0 or x = L_x are written again shifted by -+L_x, so
// that splash's map over [0, L_x) is the periodic one. splash.limits and splash.defaults fix
// the plotted range (x in [0, L_x), y in [-z_half, z_half]) and the pixels across (npix).
#include <string>

#include "solver/sph2d/particles2d.hpp"

namespace adl::sph2d {

// DIR/<prefix>neutrals.csv and DIR/<prefix>ions.csv (written atomically).
void write_splash_layer(const std::string& dir, const std::string& prefix, const Neutrals2d& n,
                        const Ions2d& i, double lx, double t_tilde);
// DIR/splash.limits and DIR/splash.defaults: fixed limits, npix pixels across, the plain
// (non-normalised) interpolation; exact: splash's exact rendering of small kernels.
void write_splash_map_settings(const std::string& dir, double lx, double z_half, int npix,
                               bool exact);

}  // namespace adl::sph2d
