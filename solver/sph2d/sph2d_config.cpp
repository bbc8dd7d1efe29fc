#include "solver/sph2d/sph2d_config.hpp"

#include <cmath>

#include "solver/core/params.hpp"
#include "solver/physics/layer.hpp"

namespace adl::sph2d {

double Sph2dConfig::k_mode() const { return 2.0 * si::pi * mode / lx; }

Sph2dConfig Sph2dConfig::from(const Params& p) {
  Sph2dConfig c;
  c.particles = p.integer("sph2d_particles");
  c.alpha0 = p.real("alpha0");
  c.tilde = p.tilde_units();
  c.tau = c.tilde.dyn_time / c.tilde.time;
  c.eps = c.tilde.eps_tilde;
  c.z_inf = layer::z_inf_tilde(c.alpha0);
  c.lx = p.real("sph2d_box") * c.z_inf;
  c.z_edge = p.real("sph2d_edge") * c.z_inf;
  c.perturbation = p.choice_as<Perturbation>("sph2d_perturbation");
  c.mode = int(p.integer("sph2d_mode"));
  c.parity = p.choice_as<Parity>("sph2d_parity");
  c.amplitude = p.real("sph2d_amplitude");
  c.mode_shape = p.choice_as<ModeShape>("sph2d_mode_shape");
  c.seed = std::uint64_t(p.integer("sph2d_seed"));
  c.mesh_x = int(p.integer("sph2d_mesh_x"));
  c.mesh_z = int(p.integer("sph2d_mesh_z"));
  c.eta = p.real("sph2d_eta");
  c.courant = p.real("sph2d_courant");
  c.av_alpha = p.real("sph2d_av_alpha");
  c.av_beta = p.real("sph2d_av_beta");
  c.relax_time = p.real("sph2d_relax");
  c.drift = p.boolean("sph_drift");
  c.drift_step = p.choice_as<DriftStep>("sph2d_drift_step");
  c.gravity = p.boolean("sph_gravity");
  c.threads = int(p.integer("sph_threads"));
  c.max_steps = p.integer("sph2d_max_steps");
  return c;
}

}  // namespace adl::sph2d
