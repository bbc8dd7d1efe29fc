#include "solver/io/particles_io.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/io/atomic_file.hpp"
#include "solver/io/hdf5_file.hpp"
#include "solver/sph/particle_table.hpp"

namespace adl::io {

namespace {
struct Column {
  const char* name;
  const std::vector<double> sph::ParticleTable::*member;
  const char* unit;
  const char* description;
};
const Column kColumns[] = {
    {"z_tilde", &sph::ParticleTable::z, "1 (tilde length, eq. 15)", "position"},
    {"rho_tilde", &sph::ParticleTable::rho, "1 (tilde density)",
     "neutral density (neutrals: summation; ions: interpolated at the ion)"},
    {"B_tilde", &sph::ParticleTable::B, "1 (tilde field)",
     "magnetic field (ions: frozen-in; neutrals: interpolated from the ions)"},
    {"vd_tilde", &sph::ParticleTable::vd, "1 (tilde drift velocity)", "ion drift velocity"},
    {"v_tilde", &sph::ParticleTable::v, "1 (tilde length per tilde time)", "particle velocity"},
    {"mass", &sph::ParticleTable::mass, "sigma_inf", "particle mass per area"},
    {"h", &sph::ParticleTable::h, "1 (tilde length)", "smoothing length"},
    {"rho_i", &sph::ParticleTable::rho_i, "kg/m^3", "ion density, eq. (2)"},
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

void write_particles_h5(H5Writer& h5, const std::string& group, const sph::ParticleTable& t) {
  h5.group(group);
  for (const Column& c : kColumns) h5.dataset(group + "/" + c.name, t.*(c.member), c.unit, c.description);
  for (const auto& [name, values] : t.extra)  // the unit is the name's suffix (T_K: kelvin)
    h5.dataset(group + "/" + name, values, name.substr(name.rfind('_') + 1),
               "energy equation: " + name);
  h5.dataset_int(group + "/flag", t.flag, "0 cloud, 1 boundary, 2 bared, 3 envelope");
  std::vector<int> id(t.id.begin(), t.id.end());
  h5.dataset_int(group + "/id", id, "particle identity");
}

}  // namespace adl::io
