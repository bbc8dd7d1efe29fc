#include "solver/sph/sph_solver.hpp"

#include <cmath>
#include <string>

#include "solver/physics/layer.hpp"
#include "solver/sph/params.hpp"
#include "solver/sph/sph_common.hpp"

namespace adl::sph {

SphConfig SphConfig::from(const Params& p) {
  SphConfig c;
  c.code = CodeUnits::paper();
  c.tilde = p.tilde_units();
  const CodeUnits& u = c.code;
  c.particles = p.integer("sph_particles");
  c.rho0 = p.real("rho0") / u.density;
  c.sound_speed = p.real("sound_speed") / u.velocity;
  c.alpha0 = p.real("alpha0");
  c.gamma_ad = p.real("gamma_ad") / u.gamma_ad;
  c.ion_c = p.real("ion_c") / std::sqrt(u.density);              // kg^1/2 m^-3/2 = density^1/2
  c.ion_c_prime = p.real("ion_c_prime") / std::pow(u.density, 2.5);  // density^5/2
  c.z_inf = layer::z_inf(c.sound_speed, c.rho0, c.alpha0, kG);
  c.sigma_inf = c.rho0 * c.z_inf;  // int_0^inf rho0 sech^2(z/z_inf) dz
  c.drift = p.boolean("sph_drift");
  c.gravity = p.boolean("sph_gravity");
  c.drift_formula = p.choice_as<DriftFormula>("sph_drift_formula");
  c.timestep = p.choice_as<TimestepMode>("sph_timestep");
  c.integrator = p.choice_as<Integrator>("sph_integrator");
  c.courant = p.real("sph_courant");
  c.eta = p.real("sph_eta");
  c.h_tolerance = p.real("sph_h_tolerance");
  c.viscosity = {p.real("sph_av_alpha"), p.real("sph_av_beta")};
  c.ion_viscosity = {p.real("sph_ion_av_alpha"), p.real("sph_ion_av_beta")};
  c.neville_points = int(p.integer("sph_neville_points"));
  c.jacobian_reuse = int(p.integer("sph_jacobian_reuse"));
  c.cloud_edge = p.real("sph_cloud_edge");
  c.boundary_depth = p.real("sph_boundary_depth");
  c.max_steps = p.integer("sph_max_steps");
  c.relax_dynamical_times = p.real("sph_relax");
  c.boundary_field = p.choice_as<SphConfig::BoundaryField>("sph_boundary_field");
  c.boundary_pair_spacing =
      p.choice_as<BoundarySpacing>("sph_boundary_spacing") == BoundarySpacing::EdgePair;
  c.edge_ions_escape = p.choice_as<EdgeIons>("sph_edge_ions") == EdgeIons::Escape;
  c.boundary_linear = p.choice_as<BoundaryExtrapolation>("sph_boundary_extrapolation") ==
                      BoundaryExtrapolation::Linear;
  c.gradient_correction = p.boolean("sph_gradient_correction");
  c.sqrt_density_placement = p.choice_as<Placement>("sph_placement") == Placement::SqrtDensity;
  c.min_dt_ratio = p.real("sph_min_dt_ratio");
  c.threads = int(p.integer("sph_threads"));
  c.energy = p.boolean("energy_equation");
  c.thermal = thermal::ThermalConfig::from(p);
  return c;
}

}  // namespace adl::sph
