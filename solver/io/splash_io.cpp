#include "solver/io/splash_io.hpp"

#include <sstream>

#include "solver/io/atomic_file.hpp"
#include "solver/sph/particle_table.hpp"

namespace adl::io {

namespace {
// The energy equation's columns when both species have the same ones (else none).
bool same_extras(const sph::ParticleTable& a, const sph::ParticleTable& b) {
  if (a.extra.size() != b.extra.size()) return false;
  for (size_t k = 0; k < a.extra.size(); ++k)
    if (a.extra[k].first != b.extra[k].first) return false;
  return true;
}

void rows(std::ostringstream& f, const sph::ParticleTable& t, int itype, bool extras) {
  for (size_t k = 0; k < t.z.size(); ++k) {
    f << t.z[k] << ',' << t.v[k] << ',' << t.h[k] << ',' << t.mass[k] << ',' << t.rho[k] << ','
      << t.B[k] << ',' << t.vd[k] << ',' << t.rho_i[k] << ',' << itype << ',' << t.flag[k] << ','
      << t.id[k];
    if (extras)
      for (const auto& [name, values] : t.extra) f << ',' << values[k];
    f << '\n';
  }
}
}  // namespace

void write_splash_csv(const std::string& path, const sph::ParticleTable& neutrals,
                      const sph::ParticleTable& ions, double t_tilde, double t_yr, long step) {
  std::ostringstream f;  // written atomically at the end
  f.precision(10);
  // splash reads the time as the first number of a header line that contains a '.'
  f << std::scientific << "# " << t_tilde << std::defaultfloat << " t~ (adlayer sph: t_yr=" << t_yr
    << " step=" << step << "; tilde units, eq. 15; itype 1 neutrals, 2 ions)\n";
  const bool extras = same_extras(neutrals, ions);
  f << "x,v,h,m,rho,B,vd,ion_density,itype,flag,id";
  if (extras)
    for (const auto& [name, values] : neutrals.extra) f << ',' << name;
  f << '\n';
  rows(f, neutrals, 1, extras);
  rows(f, ions, 2, extras);
  write_file_atomically(path, f.str());
}

void write_splash_defaults(const std::string& dir) {
  // &dataopts must come first: splash reads the groups in order
  write_file_atomically(dir + "/splash.defaults",
                        "&dataopts\n/\n"
                        "&plotopts\n iplotpartoftype = T, T,\n imarktype = 1, 4,\n"
                        " idefaultcolourtype = 2, 4,\n/\n");
}

}  // namespace adl::io
