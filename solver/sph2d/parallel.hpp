#pragma once
// OpenMP over the 2D solver's per-particle gather loops (parameter sph_threads): the loop's
// scope declares `const int adl_threads`. Each particle's sum keeps its order, so results
// are bit-identical for any thread count.
#ifdef ADL_HAVE_OPENMP
#define ADL_PARALLEL_FOR \
  _Pragma("omp parallel for schedule(dynamic, 64) num_threads(adl_threads)")
#else
#define ADL_PARALLEL_FOR
#endif
