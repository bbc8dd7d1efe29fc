// Speed of the 2D layer's step (docs/benchmarks.md, docs/layer2d.md): particle-steps per
// second at N = 16k and 64k particles (ions + neutrals), 1 and 2 threads, the fragmenting
// layer (alpha0 = 1, drift, seeded noise), after its relaxation.
#include <benchmark/benchmark.h>

#include <memory>

#include "solver/core/params.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace {
using namespace adl;

void BM_Sph2dStep(benchmark::State& state) {
  Params p;
  p.set("sph2d_particles", double(state.range(0)));
  p.set("sph_threads", double(state.range(1)));
  p.set("sph2d_box", 24.0);
  p.set("sph2d_mesh_x", 256.0);
  p.set("sph2d_perturbation", "noise");
  p.set("sph2d_amplitude", 1e-3);
  p.set("sph2d_relax", 0.5);
  sph2d::Sph2dSolver s(p);
  const double particles = double(s.neutrals().size() + s.ions().size());
  for (auto _ : state) benchmark::DoNotOptimize(s.step(1e30));
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(particles * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sph2dStep)
    ->Args({16384, 1})
    ->Args({16384, 2})
    ->Args({65536, 1})
    ->Args({65536, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
