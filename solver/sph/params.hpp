#pragma once
// The enumerations of the SPH's choice parameters (solver/sph/params.cpp) that are not
// already types of the solver (TimestepMode, Integrator, DriftFormula, BoundaryField).
namespace adl::sph {

enum class Placement { EqualMass, SqrtDensity };            // sph_placement
enum class BoundarySpacing { EdgeVolume, EdgePair };        // sph_boundary_spacing
enum class EdgeIons { Escape, Freeze };                     // sph_edge_ions
enum class BoundaryExtrapolation { Constant, Linear };      // sph_boundary_extrapolation

}  // namespace adl::sph
