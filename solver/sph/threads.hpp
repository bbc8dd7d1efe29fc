#pragma once
// Threads of the SPH's per-particle gather loops (density, cross-species sums, smoothing
// lengths, Neville interpolation), OpenMP when built with it (CMake ADL_OPENMP). Each
// particle's sum keeps its order whatever the thread count, so results are bit-identical
// for any count. One setting per process (parameter sph_threads, set by the solver); 1 by
// default, so a run uses one core unless asked.
namespace adl::sph {

int particle_threads();
void set_particle_threads(int n);  // clamped to >= 1; no effect without OpenMP
bool have_openmp();

}  // namespace adl::sph
