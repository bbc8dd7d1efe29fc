#include "solver/io/profile_h5.hpp"

#include "solver/io/hdf5_file.hpp"
#include "solver/io/quantities.hpp"

namespace adl::io {

void write_profiles_h5(const std::string& path, const std::string& solver,
                       const std::vector<Profile>& profiles, const Table& summary,
                       const Params& params, const std::string& command_line) {
  H5Writer h5(path);
  h5.provenance(params, command_line);
  h5.attribute("/provenance", "solver", solver);
  h5.attribute("/provenance", "kind", std::string("profiles"));
  const TildeUnits u = params.tilde_units();
  const std::pair<const char*, const std::vector<double> Profile::*> fields[] = {
      {"z_tilde", &Profile::z},     {"sigma_tilde", &Profile::sigma}, {"rho_tilde", &Profile::rho},
      {"B_tilde", &Profile::B},     {"vd_tilde", &Profile::vd},       {"v_tilde", &Profile::v},
  };
  h5.group("/profiles");
  for (size_t k = 0; k < profiles.size(); ++k) {
    const Profile& p = profiles[k];
    const std::string g =
        h5.time_group("/profiles", k, profiles.size(), p.t_tilde, p.t_tilde * u.time / si::yr);
    for (const auto& [name, member] : fields) h5.dataset(g + "/" + name, p.*member, profile_quantity(name, u));
    for (const auto& [name, data] : p.extra) h5.dataset(g + "/" + name, data, thermal_quantity(name));
  }
  h5.group("/summary");
  const double a = params.real("sound_speed");
  for (size_t c = 0; c < summary.columns.size(); ++c) {
    std::vector<double> col;
    for (const auto& r : summary.rows) col.push_back(r[c]);
    h5.dataset("/summary/" + summary.columns[c], col, summary_quantity(summary.columns[c], u, a));
  }
  h5.commit();
}

}  // namespace adl::io
