#pragma once
// The SPH particles in the form splash (the SPH visualiser, Debian `splash`) reads natively:
// its ascii/csv reader takes the time from the first header line and the column labels from
// the header row, and recognises x (the coordinate: ndim = 1), v (velocity), h (smoothing
// length), m (particle mass), rho (density) and itype (particle type). One file per output
// time, both species: itype 1 the neutrals, 2 the ions (docs/splash.md).
//
//   # <t~> t~ (adlayer sph: t_yr=<years> step=<n>; tilde units, eq. 15)
//   x,v,h,m,rho,B,vd,ion_density,itype,flag,id[,<energy equation>]
#include <string>

namespace adl {
namespace sph {
struct ParticleTable;
}

namespace io {

// Throws std::runtime_error naming the path if it cannot be written (atomically).
void write_splash_csv(const std::string& path, const sph::ParticleTable& neutrals,
                      const sph::ParticleTable& ions, double t_tilde, double t_yr, long step);
// DIR/splash.defaults: splash's settings (a Fortran namelist; splash fills in the rest and
// says "splash.defaults incomplete") so that both particle types are drawn, the neutrals as
// red dots and the ions as blue circles. splash reads it from the folder it is started in.
void write_splash_defaults(const std::string& dir);

}  // namespace io
}  // namespace adl
