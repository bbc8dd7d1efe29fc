// Parameters of the 2D layer (x, z): this module's section of the one parameter table.
// The layer itself (alpha0, rho0, ion law, gamma_ad) and sph_drift, sph_gravity, sph_threads
// are shared with the 1D solvers; these are the 2D solver's own.
#include "solver/core/params.hpp"
#include "solver/sph2d/sph2d_config.hpp"

namespace adl {

std::vector<ParamSpec> sph2d_param_specs() {
  using K = ParamKind;
  using sph2d::Parity;
  using sph2d::Perturbation;
  using sph2d::ModeShape;
  using sph2d::DriftStep;
  return {
      {"sph2d_particles", "1", K::Integer, 16384, 512, 4000000,
       "particles of the 2D layer, ions and neutrals together (half each)", "sph2d"},
      {"sph2d_box", "z_inf", K::Real, 12.0, 0.5, 5000.0,
       "period L_x of the layer along x, in units of z_inf", "sph2d"},
      {"sph2d_edge", "z_inf", K::Real, 3.0, 1.0, 6.0,
       "the layer is cut at |z| = sph2d_edge z_inf; the envelope beyond is replaced by its "
       "initial total pressure on the surface", "sph2d"},
      choice_spec<Perturbation>(
          "sph2d_perturbation", Perturbation::None,
          {{Perturbation::None, "none"}, {Perturbation::Mode, "mode"}, {Perturbation::Noise, "noise"}},
          "initial perturbation of the relaxed layer: none, one Fourier mode (sph2d_mode, "
          "sph2d_parity, sph2d_amplitude) or seeded noise in x (sph2d_seed)",
          "sph2d"),
      {"sph2d_mode", "1", K::Integer, 1, 1, 4096,
       "the perturbed mode: wavelengths in the box, k = 2 pi sph2d_mode / L_x", "sph2d"},
      choice_spec<Parity>("sph2d_parity", Parity::Even,
                          {{Parity::Even, "even"}, {Parity::Odd, "odd"}},
                          "parity of the perturbed mode in z: even (sausage, density "
                          "perturbed) or odd (kink, the layer bent)",
                          "sph2d"),
      {"sph2d_amplitude", "1", K::Real, 1e-3, 0.0, 0.3,
       "amplitude of the perturbation: relative density amplitude at the mid-plane (even) or "
       "displacement in z / z_inf (odd); noise: rms relative surface-density amplitude",
       "sph2d"},
      choice_spec<ModeShape>(
          "sph2d_mode_shape", ModeShape::Eigen,
          {{ModeShape::Eigen, "eigen"}, {ModeShape::Uniform, "uniform"}},
          "z-profile of an even mode's density perturbation: eigen = the fastest eigenmode of "
          "adlayer linear at this k (frozen flux or drift as sph_drift), uniform = the same "
          "relative amplitude at every z",
          "sph2d"),
      {"sph2d_seed", "1", K::Integer, 1, 0, 2147483647,
       "seed of the noise perturbation (the same seed gives the same layer)", "sph2d"},
      {"sph2d_mesh_x", "1", K::Integer, 128, 8, 8192,
       "self-gravity mesh cells along x (particle-mesh, FFT in x)", "sph2d"},
      {"sph2d_mesh_z", "1", K::Integer, 128, 8, 8192,
       "self-gravity mesh cells across the layer (exact isolated Green's function in z)", "sph2d"},
      {"sph2d_eta", "1", K::Real, 1.2, 0.8, 2.0,
       "smoothing length h = eta (m / rho)^(1/2) of both species (about 4 pi eta^2 neighbours)",
       "sph2d"},
      {"sph2d_courant", "1", K::Real, 0.3, 0.01, 1.0,
       "Courant number of the 2D step: signal speed, acceleration and drift limits", "sph2d"},
      {"sph2d_av_alpha", "1", K::Real, 1.0, 0.0, 5.0,
       "artificial viscosity alpha (Monaghan 1997 signal-velocity form) of the neutrals", "sph2d"},
      {"sph2d_av_beta", "1", K::Real, 2.0, 0.0, 10.0,
       "artificial viscosity beta (quadratic term) of the neutrals", "sph2d"},
      {"sph2d_relax", "t_dyn", K::Real, 3.0, 0.0, 100.0,
       "damped relaxation of the x-uniform layer before t = 0 (frozen flux, in dynamical "
       "times)", "sph2d"},
      choice_spec<DriftStep>(
          "sph2d_drift_step", DriftStep::Implicit,
          {{DriftStep::Explicit, "explicit"}, {DriftStep::Implicit, "implicit"}},
          "the ions' drift step: explicit (limited by the drift's diffusion, dt < h^2 / 2D) "
          "or implicit (linearised backward Euler, conjugate gradients; docs/layer2d.md)",
          "sph2d"),
      {"sph2d_max_steps", "1", K::Integer, 10000000, 1, 1000000000,
       "largest number of steps of one 2D run (a run predicted to need more is refused)",
       "sph2d"},
  };
}

}  // namespace adl
