#include "solver/sph/sph_solver.hpp"

#include <cmath>
#include <string>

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
  c.z_inf = c.sound_speed * std::sqrt((1.0 + c.alpha0) / (2.0 * si::pi * kG * c.rho0));
  c.sigma_inf = c.rho0 * c.z_inf;  // int_0^inf rho0 sech^2(z/z_inf) dz
  c.drift = p.boolean("sph_drift");
  c.gravity = p.boolean("sph_gravity");
  c.drift_formula = p.choice("sph_drift_formula") == "eq23" ? DriftFormula::Eq23
                                                            : DriftFormula::Eq24;
  const std::string ts = p.choice("sph_timestep");
  c.timestep = ts == "paper" ? TimestepMode::Paper
               : ts == "rkl2"    ? TimestepMode::Rkl2
               : ts == "implicit" ? TimestepMode::Implicit
               : ts == "courant" ? TimestepMode::Courant
                                 : TimestepMode::Diffusion;
  c.integrator = p.choice("sph_integrator") == "simple" ? Integrator::Simple : Integrator::Kdk;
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
  const std::string bf = p.choice("sph_boundary_field");
  c.boundary_field = bf == "alpha"      ? SphConfig::BoundaryField::Alpha
                     : bf == "envelope" ? SphConfig::BoundaryField::Envelope
                                        : SphConfig::BoundaryField::Constant;
  c.boundary_pair_spacing = p.choice("sph_boundary_spacing") == "edge_pair";
  c.edge_ions_escape = p.choice("sph_edge_ions") == "escape";
  c.boundary_linear = p.choice("sph_boundary_extrapolation") == "linear";
  c.gradient_correction = p.boolean("sph_gradient_correction");
  c.sqrt_density_placement = p.choice("sph_placement") == "sqrt_density";
  c.min_dt_ratio = p.real("sph_min_dt_ratio");
  c.threads = int(p.integer("sph_threads"));
  c.energy = p.boolean("energy_equation");
  c.thermal = thermal::ThermalConfig::from(p);
  return c;
}

}  // namespace adl::sph
