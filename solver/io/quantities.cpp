#include "solver/io/quantities.hpp"

#include <cmath>
#include <limits>
#include <map>

namespace adl::io {

namespace {
constexpr const char* kTilde = "1 (tilde units, eq. 15)";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Quantity unknown(const std::string& unit, const std::string& description) {
  return {unit, "unknown", kNaN, description};
}

// The SPH state's code units ([l] = 200 AU, [t] = 1e3 yr, G = mu0 = 1; solver/sph).
Quantity sph_state_quantity(const std::string& a, const std::string& units) {
  const CodeUnits c = CodeUnits::paper();
  const std::string code = "code units ([l] = 200 AU, [t] = 1e3 yr, G = mu0 = 1)";
  const std::string species = a.rfind("n_", 0) == 0 ? "neutral " : a.rfind("i_", 0) == 0 ? "ion " : "";
  const double area_mass = c.mass / (c.length * c.length);
  const double accel = c.length / (c.time * c.time);
  const std::string base = a.size() > 2 && !species.empty() ? a.substr(2) : a;
  struct Entry {
    const char* si;
    double to_si;
    const char* what;
  };
  static const std::map<std::string, Entry> table = {
      {"z", {"m", 0, "position"}},
      {"h", {"m", 0, "smoothing length"}},
      {"h_cross", {"m", 0, "smoothing length for the neutral neighbours"}},
      {"dz_prev", {"m", 0, "last step's displacement"}},
      {"v", {"m/s", 0, "velocity"}},
      {"v_half", {"m/s", 0, "leapfrog half-step velocity"}},
      {"v_prev", {"m/s", 0, "previous velocity"}},
      {"v_neutral", {"m/s", 0, "neutral velocity at the ion"}},
      {"vd", {"m/s", 0, "ion-neutral drift velocity"}},
      {"mass", {"kg/m^2", 0, "particle mass per area"}},
      {"sigma", {"kg/m^2", 0, "column density from the mid-plane to the particle"}},
      {"rho", {"kg/m^3", 0, "density by summation"}},
      {"rho_n", {"kg/m^3", 0, "neutral density at the ion"}},
      {"rho_i", {"kg/m^3", 0, "ion density, eq. (2)"}},
      {"rho_sum", {"kg/m^3", 0, "ion density by summation"}},
      {"B", {"T", 0, "magnetic field"}},
      {"flux", {"T m", 0, "frozen magnetic flux per ion"}},
      {"number", {"1/m", 0, "ion number density by summation, sum_b W_ab"}},
      {"acc", {"m/s^2", 0, "total acceleration"}},
      {"acc_pressure", {"m/s^2", 0, "acceleration by pressure and artificial viscosity"}},
      {"acc_drag", {"m/s^2", 0, "acceleration by the ion drag (Lorentz force)"}},
      {"acc_gravity", {"m/s^2", 0, "acceleration by self-gravity, eq. (25)"}},
      {"energy_acc_free", {"m/s^2", 0, "energy equation: the boundary's force accelerations"}},
      {"u", {"J/kg", 0, "specific internal energy (energy equation)"}},
      {"dudt", {"W/kg", 0, "adiabatic rate of the specific internal energy"}},
  };
  const auto it = table.find(base);
  if (it == table.end()) {
    if (ends_with(a, "_flag")) return {"1", "1", 1.0, species + "flag (flag_values, flag_meanings)"};
    if (ends_with(a, "_id") || ends_with(a, "_ids")) return number(species + "particle identity");
    if (a == "bared_events")
      return unknown("mixed: (t~, step, id, z~ in code units) per event",
                     "bared ions, four values per event");
    if (a == "energy_scalars")
      return {code, "J/m^2", area_mass * c.velocity * c.velocity,
              "energy equation: radiated energy and boundary work per area"};
    return unknown(units, "state array for an exact restart");
  }
  const std::string si = it->second.si;
  double f = 1.0;
  if (si == "m") f = c.length;
  else if (si == "m/s") f = c.velocity;
  else if (si == "kg/m^2") f = area_mass;
  else if (si == "kg/m^3") f = c.density;
  else if (si == "T") f = c.B;
  else if (si == "T m") f = c.B * c.length;
  else if (si == "1/m") f = 1.0 / c.length;
  else if (si == "m/s^2") f = accel;
  else if (si == "J/kg") f = c.velocity * c.velocity;
  else if (si == "W/kg") f = c.velocity * c.velocity / c.time;
  return {code, si, f, species + it->second.what};
}
}  // namespace

const std::vector<std::string> kFlagMeanings = {"cloud", "boundary", "bared", "envelope"};

Quantity number(const std::string& description) { return {"1", "1", 1.0, description}; }

Quantity profile_quantity(const std::string& name, const TildeUnits& u) {
  if (name == "z_tilde") return {kTilde, "m", u.length, "height above the mid-plane, eq. (15)"};
  if (name == "sigma_tilde")
    return {kTilde, "kg/m^2", u.sigma_inf, "column density from the mid-plane / sigma_inf, eq. (8)"};
  if (name == "rho_tilde") return {kTilde, "kg/m^3", u.density, "neutral density, eq. (15)"};
  if (name == "B_tilde") return {kTilde, "T", u.B, "magnetic field, eq. (15)"};
  if (name == "vd_tilde") return {kTilde, "m/s", u.vd, "ion-neutral drift velocity, eq. (15)"};
  if (name == "v_tilde") return {kTilde, "m/s", u.velocity, "neutral velocity dz~/dt~"};
  return thermal_quantity(name);
}

Quantity particle_quantity(const std::string& name, const TildeUnits& u) {
  if (name == "z_tilde") return {kTilde, "m", u.length, "position"};
  if (name == "rho_tilde")
    return {kTilde, "kg/m^3", u.density,
            "neutral density (neutrals: summation; ions: interpolated at the ion)"};
  if (name == "B_tilde")
    return {kTilde, "T", u.B, "magnetic field (ions: frozen-in; neutrals: interpolated from the ions)"};
  if (name == "vd_tilde") return {kTilde, "m/s", u.vd, "ion drift velocity"};
  if (name == "v_tilde") return {kTilde, "m/s", u.velocity, "particle velocity dz~/dt~"};
  if (name == "mass")
    return {"sigma_inf (column density of the half layer)", "kg/m^2", u.sigma_inf,
            "particle mass per area"};
  if (name == "h") return {kTilde, "m", u.length, "smoothing length"};
  if (name == "rho_i") return {"kg/m^3", "kg/m^3", 1.0, "ion density, eq. (2)"};
  return thermal_quantity(name);
}

Quantity thermal_quantity(const std::string& name) {
  const std::string what = "energy equation: " + name;
  if (ends_with(name, "_W_m3")) return {"W/m^3", "W/m^3", 1.0, what + " (heating or cooling rate)"};
  if (ends_with(name, "_J_kg")) return {"J/kg", "J/kg", 1.0, what + " (specific internal energy)"};
  if (ends_with(name, "_yr")) return {"yr", "s", si::yr, what};
  if (ends_with(name, "_K")) return {"K", "K", 1.0, what + " (temperature)"};
  if (name == "unstable") return number("energy equation: 1 where Field's criterion says unstable");
  if (name == "criterion")
    return {"W kg^-1 K^-2", "W kg^-1 K^-2", 1.0,
            "energy equation: Field's isobaric criterion d(Omega/T)/dT (< 0: unstable)"};
  return unknown("unknown", "column " + name);
}

Quantity summary_quantity(const std::string& name, const TildeUnits& u, double sound_speed) {
  if (name == "t_tilde") return {kTilde, "s", u.time, "output time"};
  if (name == "t_yr") return {"yr", "s", si::yr, "output time in years"};
  if (name == "dt_tilde") return {kTilde, "s", u.time, "last time step"};
  if (name == "wall_s") return {"s", "s", 1.0, "wall-clock time since the start of the run"};
  if (name == "B_c" || name == "B_c_tilde") return {kTilde, "T", u.B, "central magnetic field"};
  if (name == "rho_c" || name == "rho_c_tilde") return {kTilde, "kg/m^3", u.density, "central density"};
  if (name == "flux" || name == "flux_carried" || name == "flux_escaped")
    return {kTilde + std::string(" (B~ z~)"), "T m", u.B * u.length,
            name == "flux" ? "magnetic flux of the half layer, int B dz"
                           : "magnetic flux " + name.substr(5) + " (int B dz)"};
  if (name == "z_half" || name == "z_edge" || name == "com_z_tilde")
    return {kTilde, "m", u.length,
            name == "z_half" ? "half-density height" : name == "z_edge" ? "edge of the grid" : "centre of mass"};
  if (name == "v_max") return {kTilde, "m/s", u.velocity, "largest neutral speed"};
  if (name == "neutral_mass")
    return {"sigma_inf (column density of the half layer)", "kg/m^2", u.sigma_inf, "neutral mass per area"};
  if (name == "energy" || name == "kinetic_energy")
    return {"a^2 sigma_inf (dynamical units, docs/grid.md)", "J/m^2",
            sound_speed * sound_speed * u.sigma_inf,
            name == "energy" ? "total energy per area (docs/grid.md)" : "kinetic energy per area"};
  if (name == "steps" || name == "newton_iterations" || name == "bared" || name == "escaped" ||
      name == "envelope")
    return number("count: " + name);
  return unknown("unknown", "summary column " + name);
}

namespace {
// The 2D layer's state in its layer units (solver/sph2d/sph2d_config.hpp): length z~, density
// rho~, time t_dyn = u.dyn_time, velocity a = z~ / t_dyn.
Quantity sph2d_state_quantity(const std::string& a, const TildeUnits& u) {
  const std::string lu = "layer units (z~, rho~, B~, t_dyn)";
  const double v = u.length / u.dyn_time, acc = v / u.dyn_time, mass = u.density * u.length * u.length;
  struct Row {
    const char* si;
    double f;
    const char* what;
  };
  static const std::map<std::string, int> index = {
      {"n_x", 0}, {"n_z", 0}, {"i_x", 0}, {"i_z", 0}, {"n_h", 0}, {"i_h", 0},
      {"n_vx", 1}, {"n_vz", 1}, {"i_vnx", 1}, {"i_vnz", 1}, {"i_vdx", 1}, {"i_vdz", 1}, {"n_vsig", 1},
      {"n_ax", 2}, {"n_az", 2}, {"n_gx", 2}, {"n_gz", 2}, {"n_dragx", 2}, {"n_dragz", 2},
      {"n_m", 3}, {"n_rho", 4}, {"i_rho_n", 4}, {"n_p", 5}, {"i_B", 6}, {"i_flux", 7},
      {"i_fx", 8}, {"i_fz", 8}};
  const Row rows[] = {{"m", u.length, "position or smoothing length"},
                      {"m/s", v, "velocity (neutral, neutral at the ion, drift, or signal speed)"},
                      {"m/s^2", acc, "acceleration (total, gravity or drag)"},
                      {"kg/m", mass, "neutral particle mass per length along y"},
                      {"kg/m^3", u.density, "neutral density by summation"},
                      {"Pa", u.density * v * v, "neutral gas pressure"},
                      {"T", u.B, "magnetic field (along y) by summation over the ions"},
                      {"T m^2", u.B * u.length * u.length, "magnetic flux carried by the ion"},
                      {"N/m", mass * acc, "magnetic pressure force on the ion's volume"}};
  const auto it = index.find(a);
  if (it != index.end()) {
    const Row& r = rows[it->second];
    return {lu, r.si, r.f, r.what + std::string(" (") + a + ")"};
  }
  if (a == "i_id") return number("ion identity");
  if (a == "nb_start" || a == "nb_count" || a == "nb_index")
    return number("each ion's neutral neighbours (" + a + ", CSR)");
  if (a == "nb_weight") return number("the neutral neighbour's kernel weight (m / rho) W");
  if (a == "n_omega" || a == "i_omega") return number("grad-h factor Omega");
  if (a == "i_shepard") return number("sum of the neutral volumes' kernel weights at the ion");
  if (a == "i_covering") return number("neutrals whose kernel reaches the ion (0: bared)");
  if (a == "i_rho_i")
    return unknown("rho~^(1/2) + eps~ rho~^(-2)", "drift denominator of eq. (19) at the ion");
  return unknown(lu, "state array for an exact restart");
}
}  // namespace

Quantity state_quantity(const std::string& solver, const std::string& array,
                        const std::string& units, const TildeUnits& u) {
  if (solver == "sph") return sph_state_quantity(array, units);
  if (solver == "sph2d") return sph2d_state_quantity(array, u);
  if (solver == "fd" || solver == "grid") {
    if (array == "phi" || array == "phi_prev")
      return {kTilde + std::string(" (B~/rho~)"), "T m^3/kg", u.B / u.density,
              array == "phi" ? "flux-to-mass ratio at the nodes" : "flux-to-mass ratio, previous step"};
    if (array == "z" || array == "z_prev" || array == "z_initial")
      return {kTilde, "m", u.length, "face positions (" + array + ")"};
    if (array == "v" || array == "v_prev") return {kTilde, "m/s", u.velocity, "face velocities (" + array + ")"};
    if (array == "T_K") return {"K", "K", 1.0, "energy equation: temperature at the nodes"};
  }
  return unknown(units, "state array for an exact restart");
}

}  // namespace adl::io
