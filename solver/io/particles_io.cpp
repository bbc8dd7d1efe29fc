#include "solver/io/particles_io.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/io/atomic_file.hpp"
#include "solver/io/hdf5_file.hpp"
#include "solver/io/quantities.hpp"
#include "solver/sph/particle_table.hpp"

namespace adl::io {

namespace {
struct Column {
  const char* name;
  const std::vector<double> sph::ParticleTable::*member;
};
// Units and descriptions: particle_quantity (solver/io/quantities.cpp).
const Column kColumns[] = {
    {"z_tilde", &sph::ParticleTable::z}, {"rho_tilde", &sph::ParticleTable::rho},
    {"B_tilde", &sph::ParticleTable::B}, {"vd_tilde", &sph::ParticleTable::vd},
    {"v_tilde", &sph::ParticleTable::v}, {"mass", &sph::ParticleTable::mass},
    {"h", &sph::ParticleTable::h},       {"rho_i", &sph::ParticleTable::rho_i},
};
}  // namespace

void write_particles_csv(const std::string& path, const sph::ParticleTable& t, double t_tilde,
                         double t_yr, long step) {
  std::ostringstream f;  // written atomically at the end
  f.precision(10);
  f << "# t_tilde=" << t_tilde << " t_yr=" << t_yr << " step=" << step << "\n";
  for (const Column& c : kColumns) f << c.name << ",";
  for (const auto& [name, values] : t.extra) f << name << ",";  // energy equation: T_K, rates
  f << "flag,id\n";
  for (size_t k = 0; k < t.z.size(); ++k) {
    for (const Column& c : kColumns) f << (t.*(c.member))[k] << ",";
    for (const auto& [name, values] : t.extra) f << values[k] << ",";
    f << t.flag[k] << "," << t.id[k] << "\n";
  }
  write_file_atomically(path, f.str());
}

void write_particles_h5(H5Writer& h5, const std::string& group, const sph::ParticleTable& t,
                        const TildeUnits& u) {
  h5.group(group);
  for (const Column& c : kColumns) h5.dataset(group + "/" + c.name, t.*(c.member), particle_quantity(c.name, u));
  for (const auto& [name, values] : t.extra)  // energy equation: the unit is the name's suffix
    h5.dataset(group + "/" + name, values, thermal_quantity(name));
  h5.dataset_flags(group + "/flag", t.flag, kFlagMeanings, "particle flag");
  h5.dataset_int64(group + "/id", std::vector<long long>(t.id.begin(), t.id.end()),
                   number("particle identity (-1: a boundary particle without one)"));
}

}  // namespace adl::io
