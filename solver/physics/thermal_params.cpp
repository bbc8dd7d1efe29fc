// Parameters of the energy equation (paper eq. 28) and of the net cooling function
// (physics.md): this module's section of the one parameter table.
#include <cstdio>

#include "solver/core/params.hpp"
#include "solver/physics/thermal.hpp"

namespace adl {

std::vector<ParamSpec> thermal_param_specs() {
  using K = ParamKind;
  std::vector<ParamSpec> t = {
      {"energy_equation", "1", K::Boolean, 0, 0, 1,
       "solve the energy equation, eq. (28), with the net cooling function (off: isothermal)",
       "thermal"},
      {"gamma_adiabatic", "1", K::Real, 5.0 / 3.0, 1.01, 2.0,
       "adiabatic index gamma of the neutral gas in eq. (28)", "thermal"},
      {"cr_ionisation_rate", "1/s", K::Real, 3e-17, 0.0, 1e-14,
       "cosmic-ray ionisation rate zeta; 3e-17 gives the 10 K / 12 K balance of physics.md",
       "thermal"},
      {"cr_heating_coeff", "erg/s", K::Real, 3.2e-28, 0.0, 1e-25,
       "cosmic-ray heating per H2 at zeta = 1e-17 (Goldsmith & Langer 1978): "
       "Gamma_CR = coeff (zeta/1e-17) n(H2)",
       "thermal"},
      {"dust_temperature", "K", K::Real, 10.0, 1.0, 100.0, "dust temperature T_d of the gas-grain term",
       "thermal"},
      {"gas_grain_coeff", "erg cm^3/(s K^1.5)", K::Real, 1e-33, 0.0, 1e-30,
       "gas-grain coupling: Lambda_gd = coeff n^2 T^(1/2) (T - T_d) (Keto & Field 2005; "
       "published values spread by ~6)",
       "thermal"},
      {"line_cooling", "1", K::Boolean, 1, 0, 1, "molecular line cooling (Goldsmith 2001) on", "thermal"},
      {"gas_grain_cooling", "1", K::Boolean, 1, 0, 1, "gas-grain cooling on", "thermal"},
      {"cr_heating", "1", K::Boolean, 1, 0, 1, "cosmic-ray heating on", "thermal"},
      {"ad_heating", "1", K::Boolean, 1, 0, 1,
       "ambipolar (frictional) heating gamma_AD rho_i rho v_d^2 on", "thermal"},
  };
  // Goldsmith (2001) undepleted line cooling Lambda = alpha(n) (T/10 K)^beta(n), one entry per
  // tabulated density (interpolated in log n).
  const auto& table = thermal::goldsmith2001_table();
  for (size_t i = 0; i < table.size(); ++i) {
    char name[48], doc[160];
    std::snprintf(name, sizeof name, "line_alpha_%zu", i);
    std::snprintf(doc, sizeof doc,
                  "Goldsmith (2001) line cooling alpha at n(H2) = 10^%.1f cm^-3", table[i].log_n);
    t.push_back({name, "erg/(cm^3 s)", K::Real, table[i].alpha, 0.0, 1e-18, doc, "thermal"});
    std::snprintf(name, sizeof name, "line_beta_%zu", i);
    std::snprintf(doc, sizeof doc,
                  "Goldsmith (2001) line cooling exponent beta at n(H2) = 10^%.1f cm^-3",
                  table[i].log_n);
    t.push_back({name, "1", K::Real, table[i].beta, 0.0, 6.0, doc, "thermal"});
  }
  // The energy equation's coefficients act at once in both solvers that have it; the
  // adiabatic index in the fd's isobaric equation only (the SPH's u keeps its gamma).
  for (ParamSpec& spec : t)
    if (spec.name == "gamma_adiabatic")
      spec.mid_run = {"fd"};
    else if (spec.name != "energy_equation")
      spec.mid_run = {"fd", "sph"};
  return t;
}

}  // namespace adl
