#include "solver/io/profile_h5.hpp"

#include "solver/io/hdf5_file.hpp"

namespace adl::io {

void write_profiles_h5(const std::string& path, const std::string& solver,
                       const std::vector<Profile>& profiles, const Table& summary,
                       const Params& params, const std::string& command_line) {
  H5Writer h5(path);
  h5.provenance(params, command_line);
  h5.attribute("/provenance", "solver", solver);
  const TildeUnits u = params.tilde_units();
  struct Field {
    const char* name;
    const std::vector<double> Profile::*member;
    const char* description;
    const char* si_unit;
    double to_si;
  };
  const Field fields[] = {
      {"z_tilde", &Profile::z, "height above the mid-plane, eq. (15)", "m", u.length},
      {"sigma_tilde", &Profile::sigma, "column density from the mid-plane / sigma_inf, eq. (8)",
       "kg/m^2", u.sigma_inf},
      {"rho_tilde", &Profile::rho, "neutral density, eq. (15)", "kg/m^3", u.density},
      {"B_tilde", &Profile::B, "magnetic field, eq. (15)", "T", u.B},
      {"vd_tilde", &Profile::vd, "ion-neutral drift velocity, eq. (15)", "m/s", u.vd},
      {"v_tilde", &Profile::v, "neutral velocity dz~/dt~", "m/s", u.velocity},
  };
  for (const auto& p : profiles) {
    const std::string g = "/profiles/t_" + time_label(p.t_tilde);
    h5.group(g);
    h5.attribute(g, "t_tilde", p.t_tilde);
    h5.attribute(g, "t_yr", p.t_tilde * u.time / si::yr);
    for (const auto& f : fields) {
      const std::string d = g + "/" + f.name;
      h5.dataset(d, p.*(f.member), "1 (tilde units)", f.description);
      h5.attribute(d, "si_unit", std::string(f.si_unit));
      h5.attribute(d, "to_si", f.to_si);
    }
  }
  h5.group("/summary");
  for (size_t c = 0; c < summary.columns.size(); ++c) {
    std::vector<double> col;
    for (const auto& r : summary.rows) col.push_back(r[c]);
    h5.dataset("/summary/" + summary.columns[c], col, "1 (tilde units)", "summary column");
  }
  h5.commit();
}

}  // namespace adl::io
