// Parameters of the sph solver: this module's section of the one parameter table.
#include "solver/sph/params.hpp"

#include "solver/sph/sph_solver.hpp"

namespace adl {

std::vector<ParamSpec> sph_param_specs() {
  using K = ParamKind;
  using namespace sph;
  using BoundaryField = SphConfig::BoundaryField;
  return {
      // --- two-fluid SPH (paper section 3) ------------------------------------------
      {"sph_particles", "1", K::Integer, 1000, 64, 200000,
       "total particle number N: N/2 neutrals and N/2 ions, boundary particles included (below "
       "64 the boundary regions leave too few cloud particles for the layer)", "sph"},
      ParamSpec{"sph_gravity", "1", K::Boolean, 1, 0, 1,
                "self-gravity of the layer, eq. (25), on the neutrals (off: pressure, drag and drift only)",
                "sph"}
          .mid_run_in({"sph"}),
      ParamSpec{"sph_drift", "1", K::Boolean, 1, 0, 1,
                "ions drift through the neutrals (ambipolar diffusion); false: field frozen into the "
                "neutrals (ideal MHD, the Lorentz force still acts)", "sph"}
          .mid_run_in({"sph"}),
      choice_spec<DriftFormula>(
          "sph_drift_formula", DriftFormula::Eq24,
          {{DriftFormula::Eq24, "eq24"}, {DriftFormula::Eq23, "eq23"}},
          "ion drift velocity: eq24 (density inside the operator, the paper's choice) or eq23 "
          "(Hosking & Whitworth 2004)",
          "sph")
          .mid_run_in({"sph"}),
      {"sph_gradient_correction", "1", K::Boolean, 1, 0, 1,
       "normalise the field gradient of the drift by the SPH estimate of dz/dz (exact for a "
       "linear B^2, also at free edges); false: eqs. (23)-(24) as printed", "sph"},
      choice_spec<TimestepMode>(
          "sph_timestep", TimestepMode::Implicit,
          {{TimestepMode::Paper, "paper"}, {TimestepMode::Diffusion, "diffusion"}, {TimestepMode::Rkl2, "rkl2"}, {TimestepMode::Courant, "courant"}, {TimestepMode::Implicit, "implicit"}},
          "time step: paper = eq. (27) with the ion Alfven term; diffusion = eq. (27) without it "
          "plus the explicit ambipolar limit h^2/2D and the neutral magnetosonic limit; rkl2 = "
          "the hydrodynamic terms only, the ion drift super-time-stepped over the step (RKL2, "
          "Meyer, Balsara & Aslam 2014); courant = eq. (27) without the ion Alfven term and "
          "without the diffusion limit (unstable: detected and stopped, a hard case); implicit "
          "(default) = the hydrodynamic terms only, the ion drift by second-order semi-implicit "
          "BDF with its banded Jacobian (one banded solve a step)",
          "sph"),
      ParamSpec{"sph_courant", "1", K::Real, 0.6, 1e-3, 2.0,
                "Courant number C_cour of eq. (27) (the paper: 0.8 with h ~ 1.2 spacings; at the default "
                "h = 2 spacings 0.8 is beyond the neutrals' leapfrog limit in weakly magnetised layers, "
                "alpha0 = 0.1: unstable, detected)", "sph"}
          .mid_run_in({"sph"}),
      choice_spec<Integrator>(
          "sph_integrator", Integrator::Kdk,
          {{Integrator::Kdk, "kdk"}, {Integrator::Simple, "simple"}},
          "kdk: second order (leapfrog neutrals, Adams-Bashforth 2 ions); simple: the paper's "
          "first-order scheme",
          "sph"),
      {"sph_eta", "1", K::Real, 2.0, 0.8, 3.0,
       "smoothing length in mean particle spacings, h = eta m / rho", "sph"},
      {"sph_h_tolerance", "1", K::Real, 1e-6, 1e-12, 1e-2,
       "relative tolerance of the smoothing-length iteration", "sph"},
      ParamSpec{"sph_av_alpha", "1", K::Real, 1.0, 0.0, 10.0,
                "alpha of the neutral artificial viscosity (Monaghan 1992)", "sph"}
          .mid_run_in({"sph"}),
      ParamSpec{"sph_av_beta", "1", K::Real, 2.0, 0.0, 20.0,
                "beta of the neutral artificial viscosity (Monaghan 1992)", "sph"}
          .mid_run_in({"sph"}),
      ParamSpec{"sph_ion_av_alpha", "1", K::Real, 1.0, 0.0, 10.0,
                "alpha of the ion artificial viscosity Pi_ab in eqs. (23)-(24)", "sph"}
          .mid_run_in({"sph"}),
      ParamSpec{"sph_ion_av_beta", "1", K::Real, 2.0, 0.0, 20.0,
                "beta of the ion artificial viscosity Pi_ab in eqs. (23)-(24)", "sph"}
          .mid_run_in({"sph"}),
      ParamSpec{"sph_jacobian_reuse", "1", K::Integer, 8, 1, 64,
                "implicit mode: steps one drift Jacobian (and its banded factors) serves while the ions "
                "keep their order; 1 = a fresh Jacobian every step", "sph"}
          .mid_run_in({"sph"}),
      {"sph_neville_points", "1", K::Integer, 4, 1, 16,
       "nearest ions through which v_d is interpolated at the neutrals (the polynomial through "
       "them: Lagrange form for 4, Neville's algorithm otherwise)", "sph"},
      choice_spec<Placement>(
          "sph_placement", Placement::SqrtDensity,
          {{Placement::EqualMass, "equal_mass"}, {Placement::SqrtDensity, "sqrt_density"}},
          "initial particles: equal_mass (the paper; the outermost particle sits near 3.4 z_inf "
          "at N = 1000) or sqrt_density (spacing ~ rho^(-1/2), masses of eq. 20, resolves the "
          "layer out to sph_cloud_edge)",
          "sph"),
      {"sph_cloud_edge", "z_inf", K::Real, 4.5, 1.0, 10.0,
       "half thickness of the cloud in initial z / z_inf (paper: 4.5)", "sph"},
      {"sph_boundary_depth", "h", K::Real, 4.0, 0.0, 10.0,
       "depth of each boundary region in smoothing lengths (paper: 4 h)", "sph"},
      {"sph_relax", "t_dyn", K::Real, 2.0, 0.0, 1000.0,
       "damped relaxation of the initial layer (field frozen in) before t = 0, in dynamical "
       "times a / (2 pi G sigma_inf); 0 starts from the particle layout of eq. (20) as is", "sph"},
      choice_spec<BoundaryField>(
          "sph_boundary_field", BoundaryField::Envelope,
          {{BoundaryField::Constant, "constant"}, {BoundaryField::Alpha, "alpha"}, {BoundaryField::Envelope, "envelope"}, {BoundaryField::Closed, "closed"}},
          "field of the boundary ions: envelope = the envelope's initial magnetisation held, "
          "B^2/rho = alpha0 at the neutral density there (as the grid's truncated edge holds its "
          "initial B; flux leaves); constant = that of the outermost cloud ion (zero gradient); "
          "alpha = B^2/rho of the outermost cloud ion kept; closed = no ion and no flux leaves "
          "the cloud (as grid_edge = closed): the boundary ions mirror the cloud ions about the "
          "neutrals' surface (dB/dz = 0 there), the boundary neutrals carry the envelope's weight "
          "less the edge field's pressure (sph_edge_ions has no effect; isothermal only)",
          "sph"),
      choice_spec<BoundarySpacing>(
          "sph_boundary_spacing", BoundarySpacing::EdgeVolume,
          {{BoundarySpacing::EdgeVolume, "edge_volume"}, {BoundarySpacing::EdgePair, "edge_pair"}},
          "spacing of the boundary ions: edge_volume = the outermost cloud ion's own volume 1/n "
          "(its h / sph_eta of the last evaluation; they move rigidly with it); edge_pair = the "
          "spacing of the two outermost cloud ions (a close pair there packs the boundary ions and "
          "drives the edge ion out: the time step collapses at N = 16000, alpha0 = 10, C x 0.01, "
          "docs/stability.md)",
          "sph"),
      choice_spec<EdgeIons>(
          "sph_edge_ions", EdgeIons::Escape,
          {{EdgeIons::Escape, "escape"}, {EdgeIons::Freeze, "freeze"}},
          "ions that drift beyond the outermost cloud neutral: escape = leave the layer with their "
          "flux (booked as escaped, like bared ions); freeze = kept, frozen into the boundary "
          "neutrals (no drift)",
          "sph"),
      choice_spec<BoundaryExtrapolation>(
          "sph_boundary_extrapolation", BoundaryExtrapolation::Constant,
          {{BoundaryExtrapolation::Constant, "constant"}, {BoundaryExtrapolation::Linear, "linear"}},
          "pressure and drag accelerations of the boundary neutrals: constant = those of the "
          "outermost cloud neutral (the boundary region moves with the edge); linear = the paper's "
          "linear extrapolation from the two outermost cloud neutrals (fragile where they differ "
          "much: the boundary region can fold at N <= 500)",
          "sph"),
      ParamSpec{"sph_threads", "1", K::Integer, 1, 1, 64,
                "OpenMP threads on the per-particle loops (results bit-identical for any count; 1 when "
                "built without OpenMP)", "sph"}
          .mid_run_in({"sph"}),
      {"sph_min_dt_ratio", "1", K::Real, 1e-2, 0.0, 1.0,
       "stop with a message when the time step falls below this fraction of the first step "
       "(a collapsing layer); 0 never stops", "sph"},
      ParamSpec{"sph_max_steps", "1", K::Integer, 20000000, 1, 1e9,
                "a run that would need more steps stops with a message naming the limiting criterion",
                "sph"}
          .mid_run_in({"sph"}),
  };
}

}  // namespace adl
